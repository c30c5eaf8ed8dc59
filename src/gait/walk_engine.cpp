#include "quadfuzz/gait/walk_engine.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::gait {
namespace {

// An invalid configuration (check() says why) is replaced by the defaults, so that the tick
// never computes with, say, inverted limits.
GaitParams sane(const GaitParams& p) {
  return p.validate().empty() ? p : GaitParams{};
}
RobotModel sane(const RobotModel& m) {
  return m.validate().empty() ? m : RobotModel{};
}

}  // namespace

BodyVelocity stance_velocity(const PatternGenerator& pattern, double duty, int t,
                             const BodyVelocity& before, const BodyVelocity& now) noexcept {
  const int cycle = pattern.cycle_ticks();
  const int liftoff = static_cast<int>(std::lround(duty * cycle));
  BodyVelocity sum{};
  int n = 0;
  for (Leg l : kAllLegs) {
    const int lt = pattern.leg_tick_at(l, t);
    if (lt >= liftoff) continue;  // in swing
    // This stance began lt ticks ago; the leg lifted off (cycle - liftoff) ticks before
    // that, in this cycle (at or after tick 0) or in the last.
    const BodyVelocity& v = t - lt - (cycle - liftoff) >= 0 ? now : before;
    sum.vx_m_s += v.vx_m_s;
    sum.vy_m_s += v.vy_m_s;
    sum.yaw_rad_s += v.yaw_rad_s;
    ++n;
  }
  if (n == 0) return {};
  return {sum.vx_m_s / n, sum.vy_m_s / n, sum.yaw_rad_s / n};
}

KickPose kick_pose(const KickParams& p, const std::array<Vec3, kNumLegs>& homes, bool left,
                   int k) noexcept {
  KickPose out;
  out.on_ground.fill(true);
  const double side = left ? 1.0 : -1.0;
  const Vec3 shift(p.shift_x_m, side * p.shift_y_m, 0.0);
  const size_t kicker = static_cast<size_t>(index(left ? Leg::kLeftFront : Leg::kRightFront));
  const Vec3& home = homes[kicker];
  const Vec3 windup(p.windup_x_m, side * p.paw_y_m, home.z() + p.lift_z_m);
  const Vec3 strike(p.strike_x_m, side * p.paw_y_m, home.z() + p.strike_z_m);
  // Phase ends, in ticks, and the kicking paw's point at each.
  const int ends[] = {p.shift_ticks,
                      p.shift_ticks + p.lift_ticks,
                      p.shift_ticks + p.lift_ticks + p.strike_ticks,
                      p.shift_ticks + p.lift_ticks + p.strike_ticks + p.hold_ticks,
                      p.ticks() - p.unshift_ticks,
                      p.ticks()};
  const Vec3 kick_points[] = {home + shift, windup, strike, strike, home + shift, home};
  int phase = 0;
  while (phase < 5 && k >= ends[phase])
    ++phase;
  const int start = phase == 0 ? 0 : ends[phase - 1];
  const double s = std::clamp(static_cast<double>(k + 1 - start) / (ends[phase] - start), 0.0, 1.0);
  for (Leg l : kAllLegs) {
    const auto i = static_cast<size_t>(index(l));
    // The standing paws: shifted in the first phase, back in the last, still between.
    Vec3 p_stand = homes[i] + shift;
    if (phase == 0) p_stand = homes[i] + s * shift;
    if (phase == 5) p_stand = homes[i] + (1.0 - s) * shift;
    if (i != kicker || phase == 0 || phase == 5) {
      out.paws[i] = p_stand;
      continue;
    }
    out.paws[i] = kick_points[phase - 1] + s * (kick_points[phase] - kick_points[phase - 1]);
    out.on_ground[i] = phase == 4 && s >= 1.0;  // down again at the end of the lowering
  }
  return out;
}

std::vector<std::string> WalkEngine::check(const RobotModel& model, const GaitParams& params) {
  std::vector<std::string> errors = model.validate();
  for (auto& e : params.validate())
    errors.push_back(std::move(e));
  if (!errors.empty()) return errors;
  const WalkEngine probe(model, params);
  for (Leg l : kAllLegs) {
    const IkResult r = probe.kin_[static_cast<size_t>(index(l))].inverse(
        probe.home_[static_cast<size_t>(index(l))]);
    if (!r.ok())
      errors.push_back(
          std::string("gait: the stance of leg ") + std::to_string(index(l)) +
          " (stance_height_m, body_tilt_rad, home_dx_*_m, home_dy_m) is unreachable: " +
          to_string(r.status));
  }
  return errors;
}

WalkEngine::KickFit WalkEngine::kick_fit(const std::array<LegKinematics, kNumLegs>& kin,
                                         const std::array<Vec3, kNumLegs>& homes,
                                         const KickParams& kick) noexcept {
  for (const bool left : {true, false})
    for (int k = 0; k < kick.ticks(); ++k) {
      const KickPose kp = kick_pose(kick, homes, left, k);
      for (Leg l : kAllLegs) {
        const IkResult r =
            kin[static_cast<size_t>(index(l))].inverse(kp.paws[static_cast<size_t>(index(l))]);
        if (!r.ok()) return {false, left, k, index(l), r.status};
      }
    }
  return {};
}

std::string WalkEngine::kick_problem() const {
  if (kick_fit_.ok) return {};
  return std::string("gait.kick: the ") + (kick_fit_.left ? "left" : "right") + " kick's tick " +
         std::to_string(kick_fit_.tick) + " puts leg " + std::to_string(kick_fit_.leg) +
         " where it cannot reach (" + to_string(kick_fit_.status) +
         "): a kick command means STOP with this gait";
}

WalkEngine::WalkEngine(const RobotModel& model, const GaitParams& params) noexcept
    : model_(sane(model)),
      params_(sane(params)),
      pattern_(params_.cycle_ticks, params_.pattern),
      kin_{LegKinematics(model_, Leg::kLeftFront), LegKinematics(model_, Leg::kRightFront),
           LegKinematics(model_, Leg::kLeftHind), LegKinematics(model_, Leg::kRightHind)},
      clipper_(model_, params_.tick_s) {
  for (Leg l : kAllLegs) {
    const Vec3 s = model_.shoulder(l);
    const double out = is_left(l) ? params_.home_dy_m : -params_.home_dy_m;
    const double fwd = is_front(l) ? params_.home_dx_front_m : params_.home_dx_hind_m;
    // The ground as the tilted body sees it: z = -stance_height + x tan(tilt).
    const double x = s.x() + fwd;
    home_[static_cast<size_t>(index(l))] =
        Vec3(x, s.y() + out, -params_.stance_height_m + x * std::tan(params_.body_tilt_rad));
  }
  for (Leg l : kAllLegs) {
    current_[static_cast<size_t>(index(l))] = locus_for(l, BodyVelocity{}, false);
    next_[static_cast<size_t>(index(l))] = current_[static_cast<size_t>(index(l))];
  }
  const JointArray stance = stance_pose();
  clipper_.reset(stance);
  last_safe_ = stance;
  kick_fit_ = kick_fit(kin_, home_, params_.kick);
}

LocusParams WalkEngine::locus_for(Leg l, const BodyVelocity& v, bool lift) const noexcept {
  LocusParams p;
  p.home = home_[static_cast<size_t>(index(l))];
  p.stroke = stroke_for(v, p.home, params_.stance_s());
  p.stroke.z() = p.stroke.x() * std::tan(params_.body_tilt_rad);  // along the ground
  p.step_height_m = lift ? params_.step_height_m : 0.0;
  p.duty = params_.duty;
  return p;
}

JointArray WalkEngine::stance_pose() const noexcept {
  JointArray q{};
  for (Leg l : kAllLegs) {
    const IkResult r =
        kin_[static_cast<size_t>(index(l))].inverse(home_[static_cast<size_t>(index(l))]);
    for (int j = 0; j < 3; ++j)
      q[static_cast<size_t>(joint_index(l, j))] = r.q[static_cast<size_t>(j)];
  }
  return q;
}

PawState WalkEngine::paw(Leg l) const noexcept {
  const auto i = static_cast<size_t>(index(l));
  return paw_at(current_[i], next_[i], pattern_.phase(l));
}

WalkOutput WalkEngine::step(const WalkInput& in) noexcept {
  WalkOutput out;
  const StepCommand cmd = is_valid(in.command) ? in.command : StepCommand::kStop;
  const int cycle = pattern_.cycle_ticks();
  const int t = static_cast<int>(pattern_.tick() % cycle);
  if (kick_tick_ >= 0) return kick_step(in, t, cycle);
  if (is_kick(cmd) && !in.velocity) {
    if (!kick_fit_.ok) {
      if (kick_armed_) ++kicks_refused_;
      kick_armed_ = false;
    } else if (kick_armed_) {
      kick_pending_ = true;
      kick_left_ = cmd == StepCommand::kKickLeft;
      kick_armed_ = false;
    }
  } else {
    kick_armed_ = true;
    if (in.velocity || cmd != StepCommand::kStop) kick_pending_ = false;  // a walk cancels it
  }
  const BodyVelocity wanted =
      limit_velocity(params_, in.velocity ? *in.velocity : command_velocity(params_, cmd), home_);
  // Once per cycle the executed velocity moves toward the command by a bounded step.
  if (t == 0) {
    before_ = velocity_;
    velocity_ = blend_toward(params_, velocity_, wanted);
    // Standing for a whole cycle: every paw's latched step is its neutral point.
    if (kick_pending_ && before_ == BodyVelocity{} && velocity_ == BodyVelocity{}) {
      kick_pending_ = false;
      kick_tick_ = 0;
      ++kicks_;
      return kick_step(in, t, cycle);
    }
  }
  const bool standing = velocity_ == BodyVelocity{} && wanted == BodyVelocity{};
  const int liftoff_tick = static_cast<int>(std::lround(params_.duty * cycle));

  std::array<Vec3, kNumLegs> paws{};
  for (Leg l : kAllLegs) {
    const auto i = static_cast<size_t>(index(l));
    const int lt = pattern_.leg_tick(l);
    if (lt == 0) current_[i] = next_[i];  // a new stance begins with the latched step
    if (lt == liftoff_tick) {
      // Lift-off: latch the next step. The paw lifts whenever it has somewhere to go.
      LocusParams n = locus_for(l, velocity_, !standing);
      const Vec3 end = current_[i].home + 0.5 * current_[i].stroke;
      const Vec3 start = n.home - 0.5 * n.stroke;
      if ((start - end).norm() > 5e-4) n.step_height_m = params_.step_height_m;
      next_[i] = n;
    }
    const PawState ps = paw_at(current_[i], next_[i], static_cast<double>(lt) / cycle);
    out.on_ground[i] = ps.on_ground;
    paws[i] = ps.position;
  }
  plan(paws, in, out);
  out.velocity = velocity_;
  out.stance_velocity = stance_velocity(pattern_, params_.duty, t, before_, velocity_);
  out.tick = pattern_.tick();
  pattern_.advance();
  return out;
}

void WalkEngine::plan(const std::array<Vec3, kNumLegs>& paws, const WalkInput& in,
                      WalkOutput& out) noexcept {
  JointArray target{};
  bool rejected = false;
  for (Leg l : kAllLegs) {
    const auto i = static_cast<size_t>(index(l));
    const IkResult ik = kin_[i].inverse(paws[i]);
    if (!ik.ok()) {
      if (!rejected) out.ik_status = ik.status;
      rejected = true;
      continue;
    }
    for (int j = 0; j < 3; ++j)
      target[static_cast<size_t>(joint_index(l, j))] = ik.q[static_cast<size_t>(j)];
  }
  if (rejected) {
    ++unreachable_ticks_;
    for (int j = 0; j < kNumLegJoints; ++j)
      target[static_cast<size_t>(j)] = last_safe_[static_cast<size_t>(j)];
  } else {
    for (int j = 0; j < kNumLegJoints; ++j)
      last_safe_[static_cast<size_t>(j)] = target[static_cast<size_t>(j)];
  }
  target[kHeadTilt] = in.head_rad[0];
  target[kHeadPan] = in.head_rad[1];
  target[kHeadNod] = in.head_rad[2];
  out.clipped = clipper_.clip(target, out.joints);
  out.plan_rejected = rejected;
}

WalkOutput WalkEngine::kick_step(const WalkInput& in, int t, int cycle) noexcept {
  WalkOutput out;
  out.kicking = true;
  KickPose kp;
  if (kick_tick_ < params_.kick.ticks()) {
    kp = kick_pose(params_.kick, home_, kick_left_, kick_tick_);
  } else {
    kp.paws = home_;  // the tail: standing until the cycle ends
    kp.on_ground.fill(true);
  }
  out.on_ground = kp.on_ground;
  plan(kp.paws, in, out);
  out.tick = pattern_.tick();
  ++kick_tick_;
  if (kick_tick_ >= params_.kick.ticks() && t == cycle - 1) {
    // Back to the walk, from standing, at the cycle boundary.
    kick_tick_ = -1;
    velocity_ = before_ = BodyVelocity{};
    for (Leg l : kAllLegs) {
      current_[static_cast<size_t>(index(l))] = locus_for(l, BodyVelocity{}, false);
      next_[static_cast<size_t>(index(l))] = current_[static_cast<size_t>(index(l))];
    }
  }
  pattern_.advance();
  return out;
}

}  // namespace quadfuzz::gait
