// The simulated body and its world (docs/architecture.md §4, §7): an ODE world built from a
// RobotDescription, a pitch with goals (and walls on legged2004), the ball, position servos
// on the 15 joints. Joint targets in, joint state and ground truth out. Units SI; field
// frame: origin at the centre spot, +x toward the opponent goal, +y left, +z up.
//
// Determinism: one World per thread (ODE's per-thread data is allocated in the
// constructor); QuickStep's random constraint order is reseeded from the world's seed at
// construction, so the same robot, configuration and targets give bit-identical runs.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "quadfuzz/sim/robot_description.hpp"

namespace quadfuzz::sim {

/// The league's colours, coded as vision_t's landmarks (landmark_t) code them.
enum class Colour : int8_t { kPink = 0, kYellow = 1, kSkyBlue = 2 };

/// A two-colour beacon beside the pitch: a cylinder (FieldSpec's beacon_radius_m) on a white
/// base (beacon_base_m), then a band of `bottom`'s colour and above it one of `top`'s, each
/// beacon_band_m high.
struct Beacon {
  Colour top = Colour::kPink, bottom = Colour::kPink;
  double x_m = 0, y_m = 0;
};

/// A straight painted line on the pitch, along its middle, field frame, m.
struct LineSegment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct FieldSpec {
  std::string preset = "legged2005";
  double length_m = 5.4, width_m = 3.6;  // between the goal lines / the touch lines
  double goal_width_m = 0.8, goal_height_m = 0.3, goal_depth_m = 0.3, post_radius_m = 0.02;
  bool walls = false;
  double wall_height_m = 0.1, wall_margin_m = 0.1;  // walls stand this far outside the lines
  // The beacons (static cylinders the robot can bump into), and the goals' colours: the
  // opponent's goal is at +x.
  std::vector<Beacon> beacons = {{Colour::kPink, Colour::kSkyBlue, 1.35, -1.95},
                                 {Colour::kPink, Colour::kYellow, -1.35, -1.95},
                                 {Colour::kSkyBlue, Colour::kPink, 1.35, 1.95},
                                 {Colour::kYellow, Colour::kPink, -1.35, 1.95}};
  double beacon_radius_m = 0.05, beacon_base_m = 0.2, beacon_band_m = 0.1;
  Colour opponent_goal = Colour::kSkyBlue, own_goal = Colour::kYellow;
  // The white lines (what the camera reports as line points): the goal and touch lines, the
  // halfway line, the centre circle and a penalty area before each goal (depth from the goal
  // line, width across), line_width_m wide.
  double penalty_depth_m = 0.65, penalty_width_m = 1.3, centre_circle_radius_m = 0.18;
  double line_width_m = 0.025;
  static constexpr int kNumLineSegments = 11;
  /// The straight lines: two goal lines, two touch lines, the halfway line, and three sides
  /// of each penalty area (the circle is centre_circle_radius_m about the centre spot).
  std::array<LineSegment, kNumLineSegments> line_segments() const;
  /// legged2004 (about 4.2 x 2.7 m, walls, 0.6 m goals) or legged2005 (5.4 x 3.6 m, none).
  /// legged2005's four beacons stand 1350 mm either side of the halfway line on the
  /// carpet's edge (y = +-1950 mm); looking from the yellow goal (-x) to the sky-blue one,
  /// those on the right (-y) are pink over the nearer goal's colour, those on the left the
  /// goal's colour over pink. legged2004: the same arrangement at its size (x = +-1050 mm,
  /// y = +-1500 mm, outside its walls).
  static std::optional<FieldSpec> preset_named(const std::string& name);
};

struct PhysicsSpec {
  /// kDantzig: ODE's dWorldStep, which solves each step's constraints exactly (a pivoting
  /// LCP solver); kQuickStep: dWorldQuickStep, a fixed number of SOR sweeps. On this robot
  /// (links of 20 g and 4e-6 kg m^2 on a 0.75 kg body) the sweeps converge slowly: at 1 ms
  /// the walking velocities still move by up to 39 mm/s between 40 and 200 sweeps, while the
  /// exact solver at 8 ms stays within 16 mm/s of the converged result (whose own seed-to-seed
  /// spread is 21 mm/s) and runs 6x faster (bench/physics-accuracy, docs/benchmarks.md).
  enum class Solver { kQuickStep, kDantzig };
  Solver solver = Solver::kDantzig;
  double step_s = 0.008;          // one step per controller tick; must divide the 8 ms tick
  int quickstep_iterations = 40;  // kQuickStep only; 20 left the trot spongy enough to trip
  double erp = 0.2, cfm = 1e-5;
  double gravity_m_s2 = 9.81;
  double paw_friction = 0.6, body_friction = 0.5;  // 1.0: the trot trips (bench/gait_soak)
  double contact_erp = 0.2, contact_cfm = 1e-4;
  // Servo: velocity command = target rate (feed-forward) + gain x angle error, rad/s.
  double servo_gain_1_s = 40.0;
};

struct BallSpec {
  double radius_m = 0.042, mass_kg = 0.05;
  // rolling: rho, m -- the torque rho N against rolling and spinning (N: the normal force)
  double ground_friction = 0.4, rolling_friction = 0.002;
  double bounce = 0.3, robot_friction = 0.3;
};

struct WorldSpec {
  FieldSpec field;
  PhysicsSpec physics;
  BallSpec ball;
  uint64_t seed = 1;
};

/// Physics steps per controller tick; throws std::runtime_error naming physics.step_s if
/// the step does not divide the tick (the controller would run at the wrong rate).
int physics_steps_per_tick(double step_s, double tick_s);

/// A goal for the attacking side (+x): the whole ball is over the goal line
/// (x - r > length / 2) and inside the goal -- between the posts (|y| < goal width / 2),
/// in front of the back wall (x < length / 2 + depth) and under the crossbar (z < height).
/// A ball behind the goal, beside it or on top of it is not in it, wherever it crossed the
/// line. The goal's walls are solid, so a ball inside it came in through its mouth.
bool ball_in_goal(const FieldSpec& field, double ball_radius_m, const Vec3& ball) noexcept;
/// Out of play: the whole ball over a touch line (|y| - r > width / 2), or over a goal line
/// (|x| - r > length / 2) anywhere but into the opponent goal's mouth (within the posts and in
/// front of its back wall: ball_in_goal's region). A ball in the own goal is out too.
bool ball_out_of_play(const FieldSpec& field, double ball_radius_m, const Vec3& ball) noexcept;

struct RobotPose2D {
  double x_m = 0, y_m = 0, heading_rad = 0;
};

/// How far beyond the lines a pitch without walls is carpeted (starts may lie there).
inline constexpr double kCarpetMarginM = 0.3;

/// Why the robot and the ball cannot start at `robot` and `ball` (empty: they can), each
/// "robot: ..." or "ball: ...": finite, on the carpet (the lines plus kCarpetMarginM, or
/// inside the walls), the ball clear of the goals' posts and walls (ODE aborts on a ball
/// started inside a post).
std::vector<std::string> start_problems(const WorldSpec& w, const RobotPose2D& robot,
                                        const Vec3& ball);

struct Truth {
  int64_t utime = 0;
  Pose body = Pose::Identity();  // body frame in the field frame
  double heading_rad = 0, roll_rad = 0, pitch_rad = 0;
  Vec3 ball = Vec3::Zero(), ball_velocity = Vec3::Zero();
  bool fell = false;
  bool scored = false;  // the ball has been in the goal since the last reset or place_ball
};

struct JointState {
  JointArray position_rad{};
  JointArray velocity_rad_s{};
  // The trunk's accelerometer (the ERS-7 has one), body frame (+x forward, +y left, +z up),
  // m/s^2: what it reads at rest, +g along the body's up axis -- the up direction, from
  // which a controller gets its pitch and roll. The motion term is left out.
  std::array<double, 3> accel_m_s2{};
};

/// One ODE world, one ball, and `robots` robots built from the same description (a match:
/// docs/match.md). Every robot has its own bodies, servos and faults; robots collide with
/// each other, the pitch and the ball (never with themselves). The calls without a robot
/// index act on robot 0, the only one of a single-robot world.
class World {
 public:
  /// Builds the world; on failure (bad spec) errors say why and the world is not usable.
  /// Throws std::invalid_argument for a robot count outside 1..kMaxRobots.
  World(const RobotDescription& robot, const WorldSpec& spec, int robots = 1);
  static constexpr int kMaxRobots = 10;
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Places the robot (all joints at `joints`, paws on the ground) and the ball; zero
  /// velocities. The body height is found from the lowest collision shape. Throws
  /// std::runtime_error if ODE cannot simulate the start: not finite, beyond 1 km (a ball
  /// parked out of the way is fine), or the ball inside a goal's post or wall.
  void reset(const RobotPose2D& robot, const JointArray& joints, const Vec3& ball);
  /// reset() for every robot: one start pose each (throws std::invalid_argument for another
  /// count), all in the stance `joints`.
  void reset(std::span<const RobotPose2D> robots, const JointArray& joints, const Vec3& ball);
  int robot_count() const;
  /// Puts robot `robot` standing at `pose` in the stance `joints`, at rest (the referee
  /// stands a fallen robot up, or places it for a kick-off); the others, the ball and the
  /// clock go on. Throws std::runtime_error for a pose ODE cannot take (as reset()).
  void stand_robot(int robot, const RobotPose2D& pose, const JointArray& joints);

  /// Servo targets for the following steps (clamped to the joint limits).
  void set_targets(const JointArray& targets_rad) { set_targets(0, targets_rad); }
  void set_targets(int robot, const JointArray& targets_rad);
  /// A servo fault from now on (fault injection, scenario [faults]): kWeak scales the
  /// joint's torque (effort) by `strength`; kStuck holds the joint where it is with full
  /// torque, whatever the targets; kDead gives it no torque at all (limp); kNone heals it.
  enum class ServoFault : uint8_t { kNone, kWeak, kStuck, kDead };
  void set_servo_fault(int joint, ServoFault fault, double strength = 1.0);
  void set_servo_fault(int robot, int joint, ServoFault fault, double strength);
  /// One physics step of spec.physics.step_s.
  void step();
  /// Puts the ball at rest on the ground at (ball.x, ball.y) -- a kick-off after a goal --
  /// and clears the goal flag; the robot and the clock go on. False (nothing done) while the
  /// robot's body is within 0.3 m of the spot: try again later. Throws std::runtime_error for
  /// a spot ODE cannot take (as reset()).
  bool place_ball(const Vec3& ball);
  /// Carries the robot, as it stands and moves, to (x, y) facing `heading_rad`: every link
  /// turned about the vertical through the trunk and moved with it, velocities turned too (a
  /// kidnap: the referee's pick-up, without the pause). The ball stays.
  void place_robot(const RobotPose2D& pose) { place_robot(0, pose); }
  void place_robot(int robot, const RobotPose2D& pose);
  /// Sets the ball rolling (without slipping) at `velocity_m_s`, as a kick would.
  void kick_ball(const Vec3& velocity_m_s);
  /// ODE's warnings in this process so far (e.g. "LCP internal error": a step whose
  /// constraints the solver could not solve exactly), counted instead of printed, and the
  /// text of the last one.
  static uint64_t solver_messages();
  static std::string last_solver_message();

  int64_t utime() const { return utime_; }
  /// Servo commands the joints' speed limit (the URDF's velocity) cut short, summed over
  /// joints and physics steps since the world was built: how often the servos saturate.
  uint64_t servo_saturations() const { return servo_saturations(0); }
  uint64_t servo_saturations(int robot) const;
  JointState joints() const { return joints(0); }
  JointState joints(int robot) const;
  /// Robot 0's (or `robot`'s) body and the ball.
  Truth truth() const { return truth(0); }
  Truth truth(int robot) const;
  /// A named frame (e.g. "camera") in the field frame.
  Pose frame_pose(const std::string& name) const { return frame_pose(0, name); }
  Pose frame_pose(int robot, const std::string& name) const;
  /// The robot whose body touched the ball last (-1: none since the last reset or
  /// place_ball), and whether robots a and b touched in the last physics step.
  int ball_last_touched_by() const;
  bool touching(int a, int b) const;
  const WorldSpec& spec() const { return spec_; }
  const RobotDescription& robot() const { return robot_; }
  /// True if any state is NaN or inf (a blown-up simulation).
  bool diverged() const;

 private:
  void roll_resistance();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RobotDescription robot_;
  WorldSpec spec_;
  int64_t utime_ = 0;
};

}  // namespace quadfuzz::sim
