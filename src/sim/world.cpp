#include "quadfuzz/sim/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>

namespace quadfuzz::sim {

// What a geom is (outside the anonymous namespace: World::Impl holds GeomTags).
enum class Tag : uint8_t { kGround, kStatic, kPaw, kRobot, kBall };

namespace {

// ODE's messages (warnings such as a degenerate LCP) are counted, not printed: a run
// reports how many it had (World::solver_messages()) and the last one's text.
std::atomic<uint64_t> g_ode_messages{0};
std::mutex g_last_message_mutex;
std::string g_last_message;

void on_ode_message(int num, const char* fmt, va_list ap) {
  char text[256];
  std::vsnprintf(text, sizeof text, fmt, ap);
  g_ode_messages.fetch_add(1, std::memory_order_relaxed);
  const std::lock_guard<std::mutex> lock(g_last_message_mutex);
  g_last_message = "ODE message " + std::to_string(num) + ": " + text;
}

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&on_ode_message);
  });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

Eigen::Quaterniond to_quat(const dReal* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

void set_body_pose(dBodyID b, const Pose& p) {
  const Vec3 t = p.translation();
  dBodySetPosition(b, t.x(), t.y(), t.z());
  const Eigen::Quaterniond q(p.linear());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

Pose body_pose(dBodyID b) {
  Pose p = Pose::Identity();
  const dReal* t = dBodyGetPosition(b);
  p.translation() = Vec3(t[0], t[1], t[2]);
  p.linear() = to_quat(dBodyGetQuaternion(b)).normalized().toRotationMatrix();
  return p;
}

}  // namespace

namespace {

// legged2005's arrangement (FieldSpec's defaults) at another size.
std::vector<Beacon> league_beacons(double x_m, double y_m) {
  const Colour pink = Colour::kPink, blue = Colour::kSkyBlue, yellow = Colour::kYellow;
  return {{pink, blue, x_m, -y_m},
          {pink, yellow, -x_m, -y_m},
          {blue, pink, x_m, y_m},
          {yellow, pink, -x_m, y_m}};
}

}  // namespace

std::array<LineSegment, FieldSpec::kNumLineSegments> FieldSpec::line_segments() const {
  const double hx = length_m / 2, hy = width_m / 2, px = hx - penalty_depth_m,
               py = penalty_width_m / 2;
  return {{{hx, -hy, hx, hy},
           {-hx, -hy, -hx, hy},
           {-hx, hy, hx, hy},
           {-hx, -hy, hx, -hy},
           {0, -hy, 0, hy},
           {px, -py, px, py},
           {px, py, hx, py},
           {px, -py, hx, -py},
           {-px, -py, -px, py},
           {-px, py, -hx, py},
           {-px, -py, -hx, -py}}};
}

std::optional<FieldSpec> FieldSpec::preset_named(const std::string& name) {
  FieldSpec f;
  f.preset = name;
  if (name == "legged2005") return f;  // the defaults
  if (name == "legged2004") {
    f.length_m = 4.2;
    f.width_m = 2.7;
    f.goal_width_m = 0.6;
    f.penalty_depth_m = 0.45;
    f.penalty_width_m = 1.0;
    f.walls = true;
    f.beacons = league_beacons(1.05, 1.5);
    return f;
  }
  return std::nullopt;
}

// A geom's data: what it is and, for a robot's, which robot.
struct GeomTag {
  Tag kind = Tag::kGround;
  int robot = -1;
};

// One robot: a body per link, a hinge per joint, its servos' state and faults.
struct RobotBody {
  dSpaceID space = nullptr;
  std::vector<dBodyID> bodies;    // one per link
  std::vector<Pose> com_in_link;  // body (COM) frame in the link frame
  std::array<dJointID, kNumJoints> hinges{};
  JointArray targets{};
  JointArray target_rate{};  // feed-forward: the targets' rate of change, rad/s
  int64_t last_target_utime = -1;
  JointArray lo{}, hi{}, effort{}, vmax{};
  std::array<World::ServoFault, kNumJoints> fault{};  // kNone
  JointArray fault_strength{};
  uint64_t saturations = 0;  // servo commands cut to vmax
};

struct World::Impl {
  dWorldID world = nullptr;
  dSpaceID static_space = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<RobotBody> robots;
  dBodyID ball = nullptr;
  dGeomID ball_geom = nullptr;
  bool ball_on_ground = false;    // this step's collision found a ball-ground contact
  bool scored = false;            // the ball has been in the goal since the last reset
  int last_touch = -1;            // the robot that touched the ball last
  std::vector<uint8_t> touching;  // robots x robots: in contact in this step
  std::deque<GeomTag> tags;       // the geoms' data pointers point here (a deque never moves them)
  const WorldSpec* spec = nullptr;

  GeomTag* tag(Tag t, int robot = -1) {
    tags.push_back({t, robot});
    return &tags.back();
  }
  RobotBody& body(int i) { return robots.at(static_cast<size_t>(i)); }
  const RobotBody& body(int i) const { return robots.at(static_cast<size_t>(i)); }

  // The constructor's parts: the pitch (ground, goals, walls), a robot (a body per link,
  // a hinge per joint) and the ball.
  void add_pitch(const FieldSpec& f);
  void add_robot(const RobotDescription& robot, int index);
  void add_ball(const BallSpec& b);
  void collide();

  static void near(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<Impl*>(data);
    if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
      dSpaceCollide2(a, b, data, &near);
      return;
    }
    const GeomTag ga = *static_cast<GeomTag*>(dGeomGetData(a));
    const GeomTag gb = *static_cast<GeomTag*>(dGeomGetData(b));
    const Tag ta = ga.kind, tb = gb.kind;
    const bool robot_a = ta == Tag::kPaw || ta == Tag::kRobot;
    const bool robot_b = tb == Tag::kPaw || tb == Tag::kRobot;
    if (robot_a && robot_b && ga.robot == gb.robot) return;  // no self-collision
    const bool static_a = ta == Tag::kGround || ta == Tag::kStatic;
    const bool static_b = tb == Tag::kGround || tb == Tag::kStatic;
    if (static_a && static_b) return;
    constexpr int kMax = 6;
    dContactGeom cg[kMax];
    const int n = dCollide(a, b, kMax, cg, sizeof(dContactGeom));
    if (n == 0) return;
    const WorldSpec& s = *self->spec;
    dSurfaceParameters sp{};
    sp.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    sp.soft_erp = s.physics.contact_erp;
    sp.soft_cfm = s.physics.contact_cfm;
    const bool ball = ta == Tag::kBall || tb == Tag::kBall;
    const bool paw = ta == Tag::kPaw || tb == Tag::kPaw;
    if (ball) {
      const bool with_robot = robot_a || robot_b;
      if (with_robot) self->last_touch = robot_a ? ga.robot : gb.robot;
      sp.mu = with_robot ? s.ball.robot_friction : s.ball.ground_friction;
      sp.mode |= dContactBounce;
      sp.bounce = s.ball.bounce;
      sp.bounce_vel = 0.05;
      // Rolling resistance is a torque applied in step(), not ODE's dContactRolling: its
      // three extra rows made the exact (Dantzig) solver's LCP degenerate whenever the
      // ball came to rest ("LCP internal error, s <= 0" every step).
      if (ta == Tag::kGround || tb == Tag::kGround) self->ball_on_ground = true;
    } else if (robot_a && robot_b) {
      const size_t n = self->robots.size();
      self->touching[static_cast<size_t>(ga.robot) * n + static_cast<size_t>(gb.robot)] = 1;
      self->touching[static_cast<size_t>(gb.robot) * n + static_cast<size_t>(ga.robot)] = 1;
      sp.mu = s.physics.body_friction;
    } else {
      sp.mu = paw ? s.physics.paw_friction : s.physics.body_friction;
    }
    for (int i = 0; i < n; ++i) {
      dContact c{};
      c.surface = sp;
      c.geom = cg[i];
      dJointID j = dJointCreateContact(self->world, self->contacts, &c);
      dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
    }
  }
};

bool ball_in_goal(const FieldSpec& f, double r, const Vec3& ball) noexcept {
  const double line = f.length_m / 2;
  return ball.x() - r > line && ball.x() < line + f.goal_depth_m &&
         std::fabs(ball.y()) < f.goal_width_m / 2 && ball.z() < f.goal_height_m;
}

bool ball_out_of_play(const FieldSpec& f, double r, const Vec3& ball) noexcept {
  const double x = std::fabs(ball.x()), y = std::fabs(ball.y());
  const double half_l = f.length_m / 2;
  const bool in_the_goal = ball.x() > 0 && y < f.goal_width_m / 2 && x < half_l + f.goal_depth_m;
  return y - r > f.width_m / 2 || (x - r > half_l && !in_the_goal);
}

int physics_steps_per_tick(double step_s, double tick_s) {
  const long n = std::lround(tick_s / step_s);
  if (n < 1 || std::fabs(static_cast<double>(n) * step_s - tick_s) > 1e-9)
    throw std::runtime_error("physics.step_s = " + std::to_string(step_s) +
                             " s: expected a divisor of the controller's tick (" +
                             std::to_string(tick_s) + " s)");
  return static_cast<int>(n);
}

namespace {

// The pitch's fixed geometry: the goals' posts (vertical cylinders), side walls, back walls
// and roofs, and the walls round a legged2004 pitch (boxes). One list, used to build the
// world and to check that a start is clear of it.
struct PitchShape {
  bool cylinder = false;
  Vec3 centre;
  Vec3 size;  // a box's sizes; a cylinder's (radius, radius, length)
  const char* what = "goal wall";
};

std::vector<PitchShape> pitch_shapes(const FieldSpec& f) {
  std::vector<PitchShape> out;
  auto box = [&](double x, double y, double z, double sx, double sy, double sz,
                 const char* what = "goal wall") {
    out.push_back({false, Vec3(x, y, z), Vec3(sx, sy, sz), what});
  };
  for (double side : {-1.0, 1.0}) {
    const double gx = side * f.length_m / 2;
    for (double py : {-f.goal_width_m / 2, f.goal_width_m / 2}) {
      out.push_back({true, Vec3(gx + side * f.post_radius_m, py, f.goal_height_m / 2),
                     Vec3(f.post_radius_m, f.post_radius_m, f.goal_height_m), "goal post"});
      // goal box side walls
      box(gx + side * f.goal_depth_m / 2, py, f.goal_height_m / 2, f.goal_depth_m, 0.01,
          f.goal_height_m);
    }
    box(gx + side * (f.goal_depth_m + 0.005), 0, f.goal_height_m / 2, 0.01, f.goal_width_m,
        f.goal_height_m);  // back
    box(gx + side * f.goal_depth_m / 2, 0, f.goal_height_m + 0.005, f.goal_depth_m, f.goal_width_m,
        0.01);  // roof (the crossbar)
  }
  for (const Beacon& b : f.beacons) {
    const double h = f.beacon_base_m + 2 * f.beacon_band_m;
    out.push_back(
        {true, Vec3(b.x_m, b.y_m, h / 2), Vec3(f.beacon_radius_m, f.beacon_radius_m, h), "beacon"});
  }
  if (f.walls) {
    const double hx = f.length_m / 2 + f.wall_margin_m, hy = f.width_m / 2 + f.wall_margin_m;
    const double h = f.wall_height_m, t = 0.02;
    box(0, hy + t / 2, h / 2, 2 * hx, t, h, "wall");
    box(0, -hy - t / 2, h / 2, 2 * hx, t, h, "wall");
    const double seg = hy - f.goal_width_m / 2;  // beside each goal
    for (double side : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        box(side * (hx + t / 2), sy * (f.goal_width_m / 2 + seg / 2), h / 2, t, seg, h, "wall");
  }
  return out;
}

// Distance from `p` to the shape's surface (0 inside it).
double distance_to(const PitchShape& s, const Vec3& p) {
  const Vec3 d = p - s.centre;
  if (s.cylinder) {
    const double radial = std::max(0.0, std::hypot(d.x(), d.y()) - s.size.x());
    const double axial = std::max(0.0, std::fabs(d.z()) - s.size.z() / 2);
    return std::hypot(radial, axial);
  }
  return (d.cwiseAbs() - s.size / 2).cwiseMax(0.0).norm();
}

std::string mm(double x_m, double y_m) {
  auto one = [](double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, std::fabs(m) < 1e3 ? "%.1f" : "%.3g", m * 1e3);
    return std::string(buf);
  };
  return "(" + one(x_m) + ", " + one(y_m) + ") mm";
}

// What ODE cannot simulate (carpet = false) or, besides, what is off the pitch.
std::vector<std::string> problems(const WorldSpec& w, const RobotPose2D& robot, const Vec3& ball,
                                  bool on_pitch) {
  std::vector<std::string> out;
  const FieldSpec& f = w.field;
  // The carpet: the lines plus kCarpetMarginM, or inside the walls where there are some.
  const double margin = f.walls ? f.wall_margin_m : kCarpetMarginM;
  const double hx = f.length_m / 2 + margin, hy = f.width_m / 2 + margin;
  auto on_carpet = [&](double x, double y, double clearance) {
    return std::fabs(x) <= hx - clearance && std::fabs(y) <= hy - clearance;
  };
  const std::string carpet = "the carpet is |x| <= " + std::to_string(int(hx * 1e3)) +
                             " mm, |y| <= " + std::to_string(int(hy * 1e3)) + " mm";
  // Out of the way (a walk without a ball parks it far off): fine for ODE up to a kilometre.
  auto bounded = [&](double x, double y) { return std::fabs(x) <= 1e3 && std::fabs(y) <= 1e3; };
  if (!(std::isfinite(robot.x_m) && std::isfinite(robot.y_m) && std::isfinite(robot.heading_rad) &&
        std::fabs(robot.heading_rad) <= 1e3 && bounded(robot.x_m, robot.y_m)))
    out.push_back("robot: the start pose must be finite and within 1 km");
  else if (on_pitch && !(std::fabs(robot.heading_rad) <= 2 * M_PI + 1e-9))
    out.push_back("robot: the start heading must be within +-360 deg");
  else if (on_pitch && !on_carpet(robot.x_m, robot.y_m, 0))
    out.push_back("robot: start " + mm(robot.x_m, robot.y_m) + " is off the pitch (" + carpet +
                  ")");
  const double r = w.ball.radius_m;
  if (!ball.allFinite() || !bounded(ball.x(), ball.y()) || std::fabs(ball.z()) > 1e3) {
    out.push_back("ball: the start must be finite and within 1 km");
    return out;
  }
  if (on_pitch && !on_carpet(ball.x(), ball.y(), f.walls ? r : 0))
    out.push_back("ball: start " + mm(ball.x(), ball.y()) + " is off the pitch (" + carpet + ")");
  const Vec3 centre(ball.x(), ball.y(), r);  // it is dropped onto the ground
  for (const PitchShape& s : pitch_shapes(f))
    if (distance_to(s, centre) < r) {
      out.push_back("ball: start " + mm(ball.x(), ball.y()) + " overlaps a " + s.what + " at " +
                    mm(s.centre.x(), s.centre.y()) + " (the ball's radius is " +
                    std::to_string(int(std::lround(r * 1e3))) + " mm)");
      break;
    }
  return out;
}

}  // namespace

std::vector<std::string> start_problems(const WorldSpec& w, const RobotPose2D& robot,
                                        const Vec3& ball) {
  return problems(w, robot, ball, true);
}

void World::Impl::add_pitch(const FieldSpec& f) {
  Impl& m = *this;
  dGeomID ground = dCreatePlane(m.static_space, 0, 0, 1, 0);
  dGeomSetData(ground, m.tag(Tag::kGround));
  for (const PitchShape& s : pitch_shapes(f)) {
    dGeomID g = s.cylinder ? dCreateCylinder(m.static_space, s.size.x(), s.size.z())
                           : dCreateBox(m.static_space, s.size.x(), s.size.y(), s.size.z());
    dGeomSetPosition(g, s.centre.x(), s.centre.y(), s.centre.z());
    dGeomSetData(g, m.tag(Tag::kStatic));
  }
}

void World::Impl::add_robot(const RobotDescription& robot, int index) {
  RobotBody& m = body(index);
  m.space = dSimpleSpaceCreate(nullptr);
  // The robot: one body per link at its zero pose, geoms offset from the COM.
  const size_t n = robot.links.size();
  m.bodies.resize(n);
  m.com_in_link.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const LinkInfo& l = robot.links[i];
    dBodyID b = dBodyCreate(world);
    Pose com = Pose::Identity();
    com.translation() = l.com;
    m.com_in_link[i] = com;
    dMass mass;
    const Eigen::Matrix3d& I = l.inertia;
    dMassSetParameters(&mass, l.mass_kg, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                       I(1, 2));
    dBodySetMass(b, &mass);
    set_body_pose(b, l.world_at_zero * com);
    for (const Shape& s : l.collisions) {
      dGeomID g = nullptr;
      switch (s.kind) {
        case Shape::Kind::kBox:
          g = dCreateBox(m.space, s.box_size.x(), s.box_size.y(), s.box_size.z());
          break;
        case Shape::Kind::kSphere:
          g = dCreateSphere(m.space, s.radius);
          break;
        case Shape::Kind::kCylinder:
          g = dCreateCylinder(m.space, s.radius, s.length);
          break;
      }
      dGeomSetBody(g, b);
      const Pose off = com.inverse() * s.origin;
      dGeomSetOffsetPosition(g, off.translation().x(), off.translation().y(),
                             off.translation().z());
      const Eigen::Quaterniond q(off.linear());
      const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
      dGeomSetOffsetQuaternion(g, dq);
      dGeomSetData(g, tag(s.kind == Shape::Kind::kSphere ? Tag::kPaw : Tag::kRobot, index));
    }
    m.bodies[i] = b;
  }
  for (size_t k = 0; k < robot.joints.size(); ++k) {
    const JointInfo& j = robot.joints[k];
    const Pose jw = robot.links[static_cast<size_t>(j.parent)].world_at_zero * j.origin;
    const Vec3 axis = jw.linear() * j.axis;
    dJointID h = dJointCreateHinge(world, nullptr);
    // (child, parent): the hinge angle is then the child's rotation about the URDF axis.
    dJointAttach(h, m.bodies[static_cast<size_t>(j.child)],
                 m.bodies[static_cast<size_t>(j.parent)]);
    dJointSetHingeAnchor(h, jw.translation().x(), jw.translation().y(), jw.translation().z());
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(h, dParamLoStop, j.lower_rad);
    dJointSetHingeParam(h, dParamHiStop, j.upper_rad);
    dJointSetHingeParam(h, dParamFMax, j.effort_nm);
    m.hinges[k] = h;
    m.lo[k] = j.lower_rad;
    m.hi[k] = j.upper_rad;
    m.effort[k] = j.effort_nm;
    m.vmax[k] = j.velocity_rad_s;
  }
}

void World::Impl::add_ball(const BallSpec& b) {
  Impl& m = *this;
  // The ball: in no space; step() collides it with the pitch and with the robot.
  m.ball = dBodyCreate(m.world);
  dMass bm;
  dMassSetSphereTotal(&bm, b.mass_kg, b.radius_m);
  dBodySetMass(m.ball, &bm);
  m.ball_geom = dCreateSphere(nullptr, b.radius_m);
  dGeomSetBody(m.ball_geom, m.ball);
  dGeomSetData(m.ball_geom, m.tag(Tag::kBall));
}

World::World(const RobotDescription& robot, const WorldSpec& spec, int robots)
    : impl_(std::make_unique<Impl>()), robot_(robot), spec_(spec) {
  if (robots < 1 || robots > kMaxRobots)
    throw std::invalid_argument("World: " + std::to_string(robots) + " robots; expected 1.." +
                                std::to_string(kMaxRobots));
  ensure_ode();
  Impl& m = *impl_;
  m.spec = &spec_;
  m.world = dWorldCreate();
  dWorldSetGravity(m.world, 0, 0, -spec_.physics.gravity_m_s2);
  dWorldSetERP(m.world, spec_.physics.erp);
  dWorldSetCFM(m.world, spec_.physics.cfm);
  dWorldSetQuickStepNumIterations(m.world, spec_.physics.quickstep_iterations);
  dWorldSetContactSurfaceLayer(m.world, 0.0005);
  m.static_space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);

  m.add_pitch(spec_.field);
  m.robots.resize(static_cast<size_t>(robots));
  m.touching.assign(static_cast<size_t>(robots * robots), 0);
  for (int i = 0; i < robots; ++i)
    m.add_robot(robot_, i);
  m.add_ball(spec_.ball);
  dRandSetSeed(static_cast<unsigned long>(spec_.seed));
}

World::~World() {
  if (!impl_) return;
  dGeomDestroy(impl_->ball_geom);
  dJointGroupDestroy(impl_->contacts);
  for (RobotBody& r : impl_->robots)
    dSpaceDestroy(r.space);
  dSpaceDestroy(impl_->static_space);
  dWorldDestroy(impl_->world);
}

int World::robot_count() const {
  return static_cast<int>(impl_->robots.size());
}

uint64_t World::servo_saturations(int robot) const {
  return impl_->body(robot).saturations;
}

int World::ball_last_touched_by() const {
  return impl_->last_touch;
}

bool World::touching(int a, int b) const {
  const size_t n = impl_->robots.size();
  if (a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n) return false;
  return impl_->touching[static_cast<size_t>(a) * n + static_cast<size_t>(b)] != 0;
}

namespace {

// Puts one robot at `pose` with its joints at `joints`, its lowest shape on the ground, at
// rest.
void stand_at(RobotBody& m, const RobotDescription& robot, const RobotPose2D& pose,
              const JointArray& joints) {
  // Forward kinematics of the links at `joints` (links are in depth-first order: a joint's
  // child always comes after its parent).
  std::vector<Pose> link(robot.links.size(), Pose::Identity());
  std::vector<int> joint_of_child(robot.links.size(), -1);
  for (size_t k = 0; k < robot.joints.size(); ++k)
    joint_of_child[static_cast<size_t>(robot.joints[k].child)] = static_cast<int>(k);
  for (size_t i = 1; i < link.size(); ++i) {
    const int k = joint_of_child[i];
    const JointInfo& j = robot.joints[static_cast<size_t>(k)];
    const double q = std::clamp(joints[static_cast<size_t>(k)], j.lower_rad, j.upper_rad);
    Pose rot = Pose::Identity();
    rot.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    link[i] = link[static_cast<size_t>(j.parent)] * j.origin * rot;
  }
  Pose root = Pose::Identity();
  root.linear() = Eigen::AngleAxisd(pose.heading_rad, Vec3::UnitZ()).toRotationMatrix();
  root.translation() = Vec3(pose.x_m, pose.y_m, 0);
  for (size_t i = 0; i < link.size(); ++i)
    set_body_pose(m.bodies[i], root * link[i] * m.com_in_link[i]);
  // Lift the robot so that its lowest shape touches the ground.
  double lowest = HUGE_VAL;
  for (int g = 0; g < dSpaceGetNumGeoms(m.space); ++g) {
    dReal aabb[6];
    dGeomGetAABB(dSpaceGetGeom(m.space, g), aabb);
    lowest = std::min(lowest, static_cast<double>(aabb[4]));
  }
  for (dBodyID b : m.bodies) {
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0], p[1], p[2] - lowest + 0.0002);
  }
  m.targets = joints;
  m.target_rate.fill(0.0);
  m.last_target_utime = -1;
}

}  // namespace

void World::reset(const RobotPose2D& robot, const JointArray& joints, const Vec3& ball) {
  reset(std::span<const RobotPose2D>(&robot, 1), joints, ball);
}

void World::reset(std::span<const RobotPose2D> robots, const JointArray& joints, const Vec3& ball) {
  Impl& m = *impl_;
  if (robots.size() != m.robots.size())
    throw std::invalid_argument("World::reset: " + std::to_string(robots.size()) +
                                " start poses for " + std::to_string(m.robots.size()) + " robots");
  for (size_t i = 0; i < robots.size(); ++i) {
    if (std::vector<std::string> p = problems(spec_, robots[i], ball, false); !p.empty()) {
      if (robots.size() > 1) p.front() = "robot " + std::to_string(i) + ": " + p.front();
      throw std::runtime_error(p.front());
    }
  }
  for (size_t i = 0; i < robots.size(); ++i)
    stand_at(m.robots[i], robot_, robots[i], joints);
  dBodySetPosition(m.ball, ball.x(), ball.y(), spec_.ball.radius_m + 0.0002);
  dBodySetLinearVel(m.ball, 0, 0, 0);
  dBodySetAngularVel(m.ball, 0, 0, 0);
  m.scored = false;
  m.last_touch = -1;
  utime_ = 0;
  dJointGroupEmpty(m.contacts);
  dRandSetSeed(static_cast<unsigned long>(spec_.seed));
}

void World::stand_robot(int robot, const RobotPose2D& pose, const JointArray& joints) {
  // The pose alone is checked (the ball is on the centre spot for the check): the ball where
  // it is may press into a post, which is no reason to refuse the robot.
  if (const std::vector<std::string> p = problems(spec_, pose, Vec3::Zero(), false); !p.empty())
    throw std::runtime_error(p.front());
  RobotBody& m = impl_->body(robot);
  stand_at(m, robot_, pose, joints);
}

void World::set_targets(int robot, const JointArray& t) {
  RobotBody& m = impl_->body(robot);
  const double dt = m.last_target_utime >= 0 ? (utime_ - m.last_target_utime) * 1e-6 : 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double next = std::isfinite(t[k]) ? std::clamp(t[k], m.lo[k], m.hi[k]) : m.targets[k];
    // The servo follows the target's motion (feed-forward) and corrects the error (gain):
    // without the feed-forward its lag at walking speeds was 0.06 rad RMS.
    m.target_rate[k] = dt > 0 ? (next - m.targets[k]) / dt : 0.0;
    m.targets[k] = next;
  }
  m.last_target_utime = utime_;
}

void World::set_servo_fault(int joint, ServoFault fault, double strength) {
  set_servo_fault(0, joint, fault, strength);
}

void World::set_servo_fault(int robot, int joint, ServoFault fault, double strength) {
  if (joint < 0 || static_cast<size_t>(joint) >= kNumJoints)
    throw std::invalid_argument("set_servo_fault: joint " + std::to_string(joint) +
                                " is not one of the robot's 15");
  RobotBody& m = impl_->body(robot);
  m.fault[static_cast<size_t>(joint)] = fault;
  m.fault_strength[static_cast<size_t>(joint)] = std::clamp(strength, 0.0, 1.0);
}

namespace {

void drive_servos(RobotBody& m, double gain) {
  for (size_t k = 0; k < m.hinges.size(); ++k) {
    const double err = m.targets[k] - dJointGetHingeAngle(m.hinges[k]);
    const double wanted = m.target_rate[k] + gain * err;
    double v = std::clamp(wanted, -m.vmax[k], m.vmax[k]);
    if (v != wanted) ++m.saturations;
    double fmax = m.effort[k];
    switch (m.fault[k]) {
      case World::ServoFault::kNone:
        break;
      case World::ServoFault::kWeak:
        fmax *= m.fault_strength[k];
        break;
      case World::ServoFault::kStuck:
        v = 0;
        break;
      case World::ServoFault::kDead:
        fmax = 0;
        break;
    }
    dJointSetHingeParam(m.hinges[k], dParamVel, v);
    dJointSetHingeParam(m.hinges[k], dParamFMax, fmax);
  }
}

dGeomID as_geom(dSpaceID s) {
  return reinterpret_cast<dGeomID>(s);
}

}  // namespace

// One order for every step: each robot with the pitch, each pair of robots, the ball with
// the pitch and with each robot (the contact joints' order is part of the result).
void World::Impl::collide() {
  ball_on_ground = false;
  std::fill(touching.begin(), touching.end(), uint8_t{0});
  for (RobotBody& r : robots)
    dSpaceCollide2(as_geom(r.space), as_geom(static_space), this, &near);
  for (size_t i = 0; i < robots.size(); ++i)
    for (size_t j = i + 1; j < robots.size(); ++j)
      dSpaceCollide2(as_geom(robots[i].space), as_geom(robots[j].space), this, &near);
  dSpaceCollide2(ball_geom, as_geom(static_space), this, &near);
  for (RobotBody& r : robots)
    dSpaceCollide2(ball_geom, as_geom(r.space), this, &near);
}

void World::step() {
  Impl& m = *impl_;
  for (RobotBody& r : m.robots)
    drive_servos(r, spec_.physics.servo_gain_1_s);
  m.collide();
  if (m.ball_on_ground) roll_resistance();
  if (spec_.physics.solver == PhysicsSpec::Solver::kDantzig)
    dWorldStep(m.world, spec_.physics.step_s);
  else
    dWorldQuickStep(m.world, spec_.physics.step_s);
  dJointGroupEmpty(m.contacts);
  if (!m.scored) {
    const dReal* p = dBodyGetPosition(m.ball);
    m.scored = ball_in_goal(spec_.field, spec_.ball.radius_m, Vec3(p[0], p[1], p[2]));
  }
  utime_ += static_cast<int64_t>(std::llround(spec_.physics.step_s * 1e6));
}

// Rolling resistance: the ground's normal force N acts a distance rho ahead of the contact
// point, a torque of rho N against the ball's rolling and spinning (N = m g on the ground).
// A rolling ball turns about its contact point (inertia 7/5 m r^2), a spinning one about its
// centre (2/5 m r^2); the torque is capped at what stops the motion within this step, so it
// never reverses it.
void World::roll_resistance() {
  Impl& m = *impl_;
  const BallSpec& b = spec_.ball;
  const double dt = spec_.physics.step_s;
  const double limit = b.rolling_friction * b.mass_kg * spec_.physics.gravity_m_s2;
  const double mr2 = b.mass_kg * b.radius_m * b.radius_m;
  const dReal* w = dBodyGetAngularVel(m.ball);
  const Vec3 roll(w[0], w[1], 0);
  Vec3 torque = Vec3::Zero();
  if (const double r = roll.norm(); r > 0) torque -= roll / r * std::min(limit, 1.4 * mr2 * r / dt);
  if (const double z = std::fabs(w[2]); z > 0)
    torque.z() = -std::copysign(std::min(limit, 0.4 * mr2 * z / dt), w[2]);
  dBodyAddTorque(m.ball, torque.x(), torque.y(), torque.z());
}

uint64_t World::solver_messages() {
  return g_ode_messages.load(std::memory_order_relaxed);
}

std::string World::last_solver_message() {
  const std::lock_guard<std::mutex> lock(g_last_message_mutex);
  return g_last_message;
}

bool World::place_ball(const Vec3& ball) {
  Impl& m = *impl_;
  for (int i = 0; i < robot_count(); ++i) {
    const Truth t = truth(i);
    const RobotPose2D robot{t.body.translation().x(), t.body.translation().y(), t.heading_rad};
    if (const std::vector<std::string> p = problems(spec_, robot, ball, false); !p.empty())
      throw std::runtime_error(p.front());
    constexpr double kClearOfRobotM = 0.3;  // the body's half length and the head, with room
    if ((t.body.translation().head<2>() - ball.head<2>()).norm() < kClearOfRobotM) return false;
  }
  dBodySetPosition(m.ball, ball.x(), ball.y(), spec_.ball.radius_m + 0.0002);
  dBodySetLinearVel(m.ball, 0, 0, 0);
  dBodySetAngularVel(m.ball, 0, 0, 0);
  m.scored = false;
  m.last_touch = -1;
  return true;
}

void World::place_robot(int robot, const RobotPose2D& pose) {
  RobotBody& m = impl_->body(robot);
  const Truth t = truth(robot);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(pose.heading_rad - t.heading_rad, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 from(t.body.translation().x(), t.body.translation().y(), 0);
  const Vec3 to(pose.x_m, pose.y_m, 0);
  for (dBodyID b : m.bodies) {
    const dReal* p = dBodyGetPosition(b);
    const Vec3 np = to + turn * (Vec3(p[0], p[1], p[2]) - from);
    dBodySetPosition(b, np.x(), np.y(), np.z());
    const Eigen::Quaterniond q(turn *
                               to_quat(dBodyGetQuaternion(b)).normalized().toRotationMatrix());
    const dReal dq[4] = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(b, dq);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    const Vec3 nv = turn * Vec3(v[0], v[1], v[2]), nw = turn * Vec3(w[0], w[1], w[2]);
    dBodySetLinearVel(b, nv.x(), nv.y(), nv.z());
    dBodySetAngularVel(b, nw.x(), nw.y(), nw.z());
  }
}

void World::kick_ball(const Vec3& velocity_m_s) {
  dBodySetLinearVel(impl_->ball, velocity_m_s.x(), velocity_m_s.y(), velocity_m_s.z());
  // rolling without slipping on the ground: omega = z x v / r
  const double r = spec_.ball.radius_m;
  dBodySetAngularVel(impl_->ball, -velocity_m_s.y() / r, velocity_m_s.x() / r, 0);
}

JointState World::joints(int robot) const {
  const RobotBody& m = impl_->body(robot);
  JointState s;
  for (size_t k = 0; k < m.hinges.size(); ++k) {
    s.position_rad[k] = dJointGetHingeAngle(m.hinges[k]);
    s.velocity_rad_s[k] = dJointGetHingeAngleRate(m.hinges[k]);
  }
  const Eigen::Matrix3d R = (body_pose(m.bodies[0]) * m.com_in_link[0].inverse()).linear();
  const double g = spec_.physics.gravity_m_s2;
  s.accel_m_s2 = {g * R(2, 0), g * R(2, 1), g * R(2, 2)};  // R^T (0, 0, g)
  return s;
}

Truth World::truth(int robot) const {
  const Impl& m = *impl_;
  const RobotBody& r = m.body(robot);
  Truth t;
  t.utime = utime_;
  t.body = body_pose(r.bodies[0]) * r.com_in_link[0].inverse();
  const Eigen::Matrix3d R = t.body.linear();
  t.heading_rad = std::atan2(R(1, 0), R(0, 0));
  t.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  t.roll_rad = std::atan2(R(2, 1), R(2, 2));
  t.fell = R(2, 2) < 0.5;  // the body's up axis more than 60 deg from vertical
  {
    const dReal* p = dBodyGetPosition(m.ball);
    const dReal* v = dBodyGetLinearVel(m.ball);
    t.ball = Vec3(p[0], p[1], p[2]);
    t.ball_velocity = Vec3(v[0], v[1], v[2]);
    t.scored = m.scored || ball_in_goal(spec_.field, spec_.ball.radius_m, t.ball);
  }
  return t;
}

Pose World::frame_pose(int robot, const std::string& name) const {
  const NamedFrame* f = robot_.frame(name);
  if (!f) return Pose::Identity();
  const RobotBody& r = impl_->body(robot);
  const size_t i = static_cast<size_t>(f->link);
  return body_pose(r.bodies[i]) * r.com_in_link[i].inverse() * f->in_link;
}

bool World::diverged() const {
  auto bad = [](const dReal* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return true;
    return false;
  };
  for (const RobotBody& r : impl_->robots)
    for (dBodyID b : r.bodies)
      if (bad(dBodyGetPosition(b), 3) || bad(dBodyGetLinearVel(b), 3)) return true;
  return bad(dBodyGetPosition(impl_->ball), 3);
}

}  // namespace quadfuzz::sim
