#include "quadfuzz/gait/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::gait {

const char* to_string(StepCommand c) noexcept {
  static constexpr const char* kNames[] = {"MF",         "LF",        "RF",         "LT",
                                           "RT",         "BACKWARD",  "STOP",       "SIDE_LEFT",
                                           "SIDE_RIGHT", "KICK_LEFT", "KICK_RIGHT", "SPRINT"};
  return is_valid(c) ? kNames[static_cast<int>(c)] : "?";
}

const char* to_string(IkStatus s) noexcept {
  switch (s) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kTooFar:
      return "out of reach";
    case IkStatus::kAbductorRange:
      return "sideways offset out of the abductor's range";
    case IkStatus::kJointLimits:
      return "no solution within the joint limits";
    case IkStatus::kNotFinite:
      return "target not finite";
  }
  return "?";
}

JointLimit RobotModel::limit(int joint) const {
  if (joint == kHeadTilt) return head_tilt;
  if (joint == kHeadPan) return head_pan;
  if (joint == kHeadNod) return head_nod;
  const Leg l = static_cast<Leg>(joint / 3);
  switch (joint % 3) {
    case 0:
      return is_front(l) ? j1 : JointLimit{-j1.max_rad, -j1.min_rad, j1.max_speed_rad_s};
    case 1:
      return j2;
    default:
      return j3;
  }
}

std::vector<std::string> RobotModel::validate() const {
  std::vector<std::string> e;
  auto length = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      e.push_back(std::string("robot.") + name + ": expected a finite length > 0 m");
  };
  length(shoulder_x_m, "shoulder_x_m");
  length(shoulder_y_m, "shoulder_y_m");
  length(front.upper_m, "front.upper_m");
  length(front.lower_m, "front.lower_m");
  length(hind.upper_m, "hind.upper_m");
  length(hind.lower_m, "hind.lower_m");
  if (!std::isfinite(front.knee_offset_m) || !std::isfinite(hind.knee_offset_m))
    e.push_back("robot.knee_offset_m: expected a finite value (m)");
  const std::pair<const char*, const JointLimit*> joints[] = {{"j1", &j1},
                                                              {"j2", &j2},
                                                              {"j3", &j3},
                                                              {"head_tilt", &head_tilt},
                                                              {"head_pan", &head_pan},
                                                              {"head_nod", &head_nod}};
  for (const auto& [name, j] : joints) {
    if (!(std::isfinite(j->min_rad) && std::isfinite(j->max_rad) && j->min_rad < j->max_rad))
      e.push_back(std::string("robot.") + name + ": expected finite limits min < max (rad)");
    if (!(std::isfinite(j->max_speed_rad_s) && j->max_speed_rad_s > 0))
      e.push_back(std::string("robot.") + name + ": expected a speed limit > 0 rad/s");
  }
  return e;
}

LegKinematics::LegKinematics(const RobotModel& model, Leg leg) noexcept
    : leg_(leg),
      g_(model.leg(leg)),
      shoulder_(model.shoulder(leg)),
      sx_(is_front(leg) ? 1.0 : -1.0),
      sy_(is_left(leg) ? 1.0 : -1.0),
      j1_(model.limit(joint_index(leg, 0))),
      j2_(model.limit(joint_index(leg, 1))),
      j3_(model.limit(joint_index(leg, 2))),
      knee_r_(std::hypot(g_.upper_m, g_.knee_offset_m)),
      knee_phi_(std::atan2(g_.knee_offset_m, g_.upper_m)) {}

Vec3 LegKinematics::to_local(const Vec3& b) const noexcept {
  const Vec3 d = b - shoulder_;
  return {sx_ * d.x(), sy_ * d.y(), d.z()};
}

Vec3 LegKinematics::to_body(const Vec3& l) const noexcept {
  return shoulder_ + Vec3{sx_ * l.x(), sy_ * l.y(), l.z()};
}

bool LegKinematics::within_limits(const LegAngles& q) const noexcept {
  auto in = [](double v, const JointLimit& j) { return v >= j.min_rad && v <= j.max_rad; };
  return in(q[0], j1_) && in(q[1], j2_) && in(q[2], j3_);
}

Vec3 LegKinematics::forward(const LegAngles& q) const noexcept {
  const double q1 = sx_ * q[0];  // leg-frame rotator angle
  const double q2 = q[1], q3 = q[2];
  // Thigh frame: knee at (e, 0, -L1), paw = knee + Ry(q3) (0, 0, -L2).
  const double vx = g_.knee_offset_m - g_.lower_m * std::sin(q3);
  const double vz = -g_.upper_m - g_.lower_m * std::cos(q3);
  // Rx(q2): y' = -vz sin q2, z' = vz cos q2.
  const double ay = -vz * std::sin(q2);
  const double az = vz * std::cos(q2);
  // Ry(-q1): x' = x cos q1 - z sin q1, z' = x sin q1 + z cos q1.
  const double c1 = std::cos(q1), s1 = std::sin(q1);
  return to_body({vx * c1 - az * s1, ay, vx * s1 + az * c1});
}

IkResult LegKinematics::inverse(const Vec3& paw_body) const noexcept {
  IkResult r;
  if (!paw_body.allFinite()) return r;  // kNotFinite
  const Vec3 p = to_local(paw_body);
  const double L1 = g_.upper_m, L2 = g_.lower_m, e = g_.knee_offset_m;
  // |p|^2 = e^2 + L1^2 + L2^2 + 2 L2 (L1 cos q3 - e sin q3) = ... + 2 L2 R cos(q3 + phi)
  const double R = knee_r_, phi = knee_phi_;
  const double c = (p.squaredNorm() - e * e - L1 * L1 - L2 * L2) / (2.0 * L2 * R);
  if (c > 1.0 || c < -1.0) {
    r.status = IkStatus::kTooFar;
    return r;
  }
  const double knee_branch[2] = {std::acos(c) - phi, -std::acos(c) - phi};
  IkStatus worst = IkStatus::kJointLimits;
  for (double q3 : knee_branch) {
    const double vx = e - L2 * std::sin(q3);
    const double vz = -L1 - L2 * std::cos(q3);  // < 0 while the knee folds less than ~150 deg
    if (vz >= 0) continue;
    const double sin_q2 = p.y() / -vz;
    if (sin_q2 > 1.0 || sin_q2 < -1.0) {
      worst = IkStatus::kAbductorRange;
      continue;
    }
    // Two abductor branches: asin's, and its mirror beyond 90 deg (J2 reaches 93 deg).
    const double q2_principal = std::asin(sin_q2);
    for (const double q2 : {q2_principal, M_PI - q2_principal}) {
      const double az = vz * std::cos(q2);
      // (p.x, p.z) is (vx, az) rotated by q1 in the x-z plane.
      double q1 = std::atan2(p.z(), p.x()) - std::atan2(az, vx);
      if (q1 > M_PI) q1 -= 2 * M_PI;
      if (q1 <= -M_PI) q1 += 2 * M_PI;
      LegAngles q = {sx_ * q1, q2, q3};
      // A solution on a limit comes back a rounding error away from it (acos, atan2):
      // accept 1e-9 rad beyond a limit and clamp it in (1e-9 rad moves the paw < 1 nm).
      constexpr double kSlack = 1e-9;
      const JointLimit* lim[3] = {&j1_, &j2_, &j3_};
      bool inside = true;
      for (size_t k = 0; k < 3; ++k) {
        if (q[k] < lim[k]->min_rad - kSlack || q[k] > lim[k]->max_rad + kSlack) inside = false;
        q[k] = std::clamp(q[k], lim[k]->min_rad, lim[k]->max_rad);
      }
      if (inside) {
        r.status = IkStatus::kOk;
        r.q = q;
        return r;
      }
    }
  }
  r.status = worst;
  return r;
}

}  // namespace quadfuzz::gait
