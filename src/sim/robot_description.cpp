#include "quadfuzz/sim/robot_description.hpp"
#include "quadfuzz/core/text_file.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace quadfuzz::sim {
namespace {

Pose to_pose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  return out;
}

// A robot a few decimetres across: any offset beyond this is a typo, and ODE asserts (aborts)
// on the non-finite rotations and contacts such numbers make.
constexpr double kMaxExtentM = 10;

struct Builder {
  std::string source;
  std::vector<std::string> errors;
  RobotDescription robot;
  std::map<std::string, int> link_index;    // urdf link -> merged link index
  std::map<std::string, Pose> link_offset;  // urdf link frame in its merged link's frame
  std::array<bool, kNumJoints> have_joint{};

  void error(const std::string& what) { errors.push_back(source + ": " + what); }

  // The pose of `what`, checked: finite, within kMaxExtentM of its parent.
  Pose pose(const urdf::Pose& p, const std::string& what) {
    const Vec3 xyz(p.position.x, p.position.y, p.position.z);
    const Eigen::Vector4d q(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w);
    if (!xyz.allFinite() || !q.allFinite() || xyz.cwiseAbs().maxCoeff() > kMaxExtentM) {
      error(what + ": origin must be finite and within " + std::to_string(int(kMaxExtentM)) +
            " m (xyz " + std::to_string(xyz.x()) + " " + std::to_string(xyz.y()) + " " +
            std::to_string(xyz.z()) + ")");
      return Pose::Identity();
    }
    return to_pose(p);
  }

  // A size: finite, > 0 and at most kMaxExtentM.
  bool size_ok(double v) { return v > 0 && v <= kMaxExtentM; }

  void add_geometry(LinkInfo& into, const urdf::Link& link, const Pose& offset) {
    std::vector<urdf::CollisionSharedPtr> cols = link.collision_array;
    if (cols.empty() && link.collision) cols.push_back(link.collision);
    for (const auto& c : cols) {
      if (!c || !c->geometry) continue;
      Shape s;
      s.origin = offset * pose(c->origin, "link '" + link.name + "' collision");
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto* b = static_cast<const urdf::Box*>(c->geometry.get());
          s.kind = Shape::Kind::kBox;
          s.box_size = Vec3(b->dim.x, b->dim.y, b->dim.z);
          if (!(size_ok(s.box_size.x()) && size_ok(s.box_size.y()) && size_ok(s.box_size.z())))
            error("link '" + link.name + "': box sizes must be > 0 and <= 10 m");
          break;
        }
        case urdf::Geometry::SPHERE: {
          s.kind = Shape::Kind::kSphere;
          s.radius = static_cast<const urdf::Sphere*>(c->geometry.get())->radius;
          if (!size_ok(s.radius))
            error("link '" + link.name + "': sphere radius must be > 0 and <= 10 m");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto* cy = static_cast<const urdf::Cylinder*>(c->geometry.get());
          s.kind = Shape::Kind::kCylinder;
          s.radius = cy->radius;
          s.length = cy->length;
          if (!(size_ok(s.radius) && size_ok(s.length)))
            error("link '" + link.name + "': cylinder radius and length must be > 0 and <= 10 m");
          break;
        }
        default:
          error("link '" + link.name +
                "': collision geometry must be a box, sphere or cylinder (meshes are not "
                "simulated)");
          continue;
      }
      into.collisions.push_back(s);
    }
  }

  // Adds link's mass (at offset in `into`'s frame) to `into`.
  void add_mass(LinkInfo& into, const urdf::Link& link, const Pose& offset) {
    if (!link.inertial) return;
    const auto& in = *link.inertial;
    if (!(in.mass >= 0 && in.mass <= 1e3)) {
      error("link '" + link.name + "': mass must be >= 0 and <= 1000 kg");
      return;
    }
    const Pose com_pose = offset * pose(in.origin, "link '" + link.name + "' inertial");
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (in.mass > 0) {
      // A body's inertia is symmetric positive definite and its principal moments obey the
      // triangle inequality; ODE aborts on one that is not.
      bool ok = I.allFinite();
      if (ok) {
        const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
        ok = p.minCoeff() > 0 && p(0) + p(1) >= p(2) * (1 - 1e-9);
      }
      if (!ok) {
        error("link '" + link.name +
              "': inertia must be positive definite (principal moments > 0, each at most the "
              "sum of the other two) for a mass > 0");
        return;
      }
    }
    const Eigen::Matrix3d R = com_pose.linear();
    const Eigen::Matrix3d I_rot = R * I * R.transpose();
    const Vec3 c = com_pose.translation();
    const double m_total = into.mass_kg + in.mass;
    if (m_total <= 0) return;
    const Vec3 new_com = (into.com * into.mass_kg + c * in.mass) / m_total;
    // Parallel-axis theorem to the new COM.
    auto shift = [](double m, const Vec3& d) {
      return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    };
    into.inertia = into.inertia + shift(into.mass_kg, into.com - new_com) + I_rot +
                   shift(in.mass, c - new_com);
    into.com = new_com;
    into.mass_kg = m_total;
  }

  void visit(const urdf::Link& link, int merged_into, const Pose& offset, const Pose& world) {
    int self = merged_into;
    if (merged_into < 0) {
      self = static_cast<int>(robot.links.size());
      LinkInfo li;
      li.name = link.name;
      li.world_at_zero = world;
      robot.links.push_back(li);
    }
    link_index[link.name] = self;
    link_offset[link.name] = offset;
    add_mass(robot.links[static_cast<size_t>(self)], link, offset);
    add_geometry(robot.links[static_cast<size_t>(self)], link, offset);
    robot.frames.push_back({link.name, self, offset});
    for (const auto& j : link.child_joints) {
      const urdf::Link* child = nullptr;
      for (const auto& cl : link.child_links)
        if (cl->name == j->child_link_name) child = cl.get();
      if (!child) continue;
      const Pose jo = pose(j->parent_to_joint_origin_transform, "joint '" + j->name + "'");
      if (j->type == urdf::Joint::FIXED) {
        visit(*child, self, offset * jo, world * jo);
        continue;
      }
      if (j->type != urdf::Joint::REVOLUTE) {
        error("joint '" + j->name + "': only revolute and fixed joints are simulated");
        continue;
      }
      if (!j->limits) {
        error("joint '" + j->name + "': a revolute joint needs <limit>");
        continue;
      }
      int slot = -1;
      for (size_t k = 0; k < kJointNames.size(); ++k)
        if (j->name == kJointNames[k]) slot = static_cast<int>(k);
      if (slot < 0) {
        error("joint '" + j->name + "': not one of the robot's 15 joints (lf_j1 .. head_nod)");
        continue;
      }
      JointInfo ji;
      ji.name = j->name;
      ji.parent = self;
      ji.origin = offset * jo;  // in the merged parent link's frame
      ji.axis = Vec3(j->axis.x, j->axis.y, j->axis.z);
      if (!ji.axis.allFinite() || ji.axis.norm() < 1e-9) {
        error("joint '" + j->name + "': axis must be finite and not zero");
        continue;
      }
      ji.axis.normalize();
      ji.lower_rad = j->limits->lower;
      ji.upper_rad = j->limits->upper;
      ji.effort_nm = j->limits->effort;
      ji.velocity_rad_s = j->limits->velocity;
      if (!(ji.lower_rad < ji.upper_rad) || !std::isfinite(ji.lower_rad) ||
          !std::isfinite(ji.upper_rad))
        error("joint '" + j->name + "': finite limits with lower < upper expected");
      if (!(ji.effort_nm > 0 && std::isfinite(ji.effort_nm)) ||
          !(ji.velocity_rad_s > 0 && std::isfinite(ji.velocity_rad_s)))
        error("joint '" + j->name + "': limit effort and velocity must be > 0 (the servo's)");
      const int child_index = static_cast<int>(robot.links.size());
      ji.child = child_index;
      robot.joints[static_cast<size_t>(slot)] = ji;
      have_joint[static_cast<size_t>(slot)] = true;
      visit(*child, -1, Pose::Identity(), world * jo);
    }
  }
};

}  // namespace

const NamedFrame* RobotDescription::frame(const std::string& n) const {
  for (const auto& f : frames)
    if (f.name == n) return &f;
  return nullptr;
}

double RobotDescription::total_mass_kg() const {
  double m = 0;
  for (const auto& l : links)
    m += l.mass_kg;
  return m;
}

RobotLoad load_robot_from_string(const std::string& xml, const std::string& source) {
  RobotLoad out;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) {
    out.errors.push_back(source + ": not a valid URDF (urdfdom's message above names the element)");
    return out;
  }
  Builder b;
  b.source = source;
  b.robot.name = model->getName();
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) {
    out.errors.push_back(source + ": no root link");
    return out;
  }
  b.visit(*root, -1, Pose::Identity(), Pose::Identity());
  for (size_t k = 0; k < kJointNames.size(); ++k)
    if (!b.have_joint[k]) b.error(std::string("joint '") + kJointNames[k] + "' is missing");
  for (const auto& l : b.robot.links)
    if (!(l.mass_kg > 0)) b.error("link '" + l.name + "': a moving link needs a mass > 0");
  out.errors = std::move(b.errors);
  if (out.errors.empty()) out.robot = std::move(b.robot);
  return out;
}

RobotLoad load_robot(const std::string& path) {
  std::string text;
  if (std::string e = core::read_text_file(path, core::kMaxDataBytes, text); !e.empty())
    return {std::nullopt, {std::move(e)}};
  return load_robot_from_string(text, path);
}

}  // namespace quadfuzz::sim
