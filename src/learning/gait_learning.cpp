#include "quadfuzz/learning/gait_learning.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/motion_node.hpp"

namespace quadfuzz::learning {
namespace {

// The genes: the gait file's key, its bounds, and the field it fills.
struct Binding {
  const char* name;
  double lo, hi;
  double gait::GaitParams::*field;  // nullptr: cycle_ticks (an integer)
};
constexpr Binding kGenes[] = {
    {"cycle_ticks", 32, 64, nullptr},
    {"duty", 0.4, 0.7, &gait::GaitParams::duty},
    {"stance.height_m", 0.08, 0.12, &gait::GaitParams::stance_height_m},
    {"stance.body_tilt_rad", -0.15, 0.15, &gait::GaitParams::body_tilt_rad},
    {"stance.front_dx_m", -0.01, 0.05, &gait::GaitParams::home_dx_front_m},
    {"stance.hind_dx_m", -0.03, 0.04, &gait::GaitParams::home_dx_hind_m},
    {"stance.dy_m", 0.0, 0.03, &gait::GaitParams::home_dy_m},
    {"stance.step_height_m", 0.004, 0.03, &gait::GaitParams::step_height_m},
    {"commands.forward_m_s", 0.15, 0.5, &gait::GaitParams::forward_m_s},
    {"limits.max_stroke_m", 0.05, 0.14, &gait::GaitParams::max_stroke_m},
    {"blending.max_dv_m_s", 0.05, 0.25, &gait::GaitParams::max_dv_m_s},
};

double clamp_gene(double v, double lo, double hi) {
  return std::isfinite(v) ? std::clamp(v, lo, hi) : lo;
}

}  // namespace

GaitGenome::GaitGenome(const gait::GaitParams& base) : base_(base) {
  for (const Binding& b : kGenes)
    genes_.push_back({b.name, b.lo, b.hi});
}

Genes GaitGenome::encode(const gait::GaitParams& p) const {
  Genes g;
  for (const Binding& b : kGenes)
    g.push_back(clamp_gene(b.field ? p.*b.field : static_cast<double>(p.cycle_ticks), b.lo, b.hi));
  return g;
}

gait::GaitParams GaitGenome::decode(const Genes& g) const {
  gait::GaitParams p = base_;
  for (size_t i = 0; i < std::size(kGenes) && i < g.size(); ++i) {
    const Binding& b = kGenes[i];
    if (b.field)
      p.*b.field = g[i];
    else
      p.cycle_ticks = 4 * static_cast<int>(std::lround(g[i] / 4));
  }
  // A stance of whole ticks (GaitParams::validate).
  p.duty = std::round(p.duty * p.cycle_ticks) / p.cycle_ticks;
  p.max_vx_m_s = std::max(p.max_vx_m_s, p.forward_m_s);
  return p;
}

bool walks_within_servo_limits(const gait::GaitParams& p) {
  for (int c = 0; c < gait::kNumStepCommands; ++c) {
    gait::WalkEngine w(gait::RobotModel{}, p);
    gait::WalkInput in;
    in.command = static_cast<gait::StepCommand>(c);
    for (int t = 0; t < 8 * p.cycle_ticks; ++t) {
      const gait::WalkOutput o = w.step(in);
      if (o.plan_rejected || o.clipped > 0) return false;
    }
  }
  return true;
}

bool GaitGenome::valid(const Genes& g) const {
  if (g.size() != size()) return false;
  const gait::GaitParams p = decode(g);
  return gait::WalkEngine::check(gait::RobotModel{}, p).empty() && walks_within_servo_limits(p);
}

GeneSpace GaitGenome::space() const {
  GeneSpace s;
  for (const GaitGene& g : genes_) {
    s.lo.push_back(g.lo);
    s.hi.push_back(g.hi);
  }
  s.valid = [self = *this](const Genes& g) { return self.valid(g); };
  s.what = "gait";
  return s;
}

std::vector<std::string> GaitFitnessParams::validate() const {
  std::vector<std::string> e;
  if (!(seconds > 0 && seconds <= 600)) e.push_back("fitness.seconds: expected 0 < s <= 600");
  if (!(mixed_s >= 0 && mixed_s < seconds))
    e.push_back("fitness.mixed_s: expected 0 <= s < fitness.seconds");
  if (trials < 1) e.push_back("fitness.trials: expected at least 1");
  for (double w :
       {drift_free_deg_per_m, drift_weight, tilt_free_rad, tilt_weight, saturation_weight})
    if (!(std::isfinite(w) && w >= 0)) {
      e.push_back("fitness: penalty bounds and weights must be finite and >= 0");
      break;
    }
  if (!std::isfinite(fall_fitness)) e.push_back("fitness.fall_fitness: expected a finite value");
  return e;
}

nlohmann::json GaitTrialResult::to_json() const {
  return {{"fell", fell},
          {"speed_m_s", speed_m_s},
          {"drift_deg_per_m", drift_deg_per_m},
          {"tilt_rms_rad", tilt_rms_rad},
          {"mean_pitch_rad", mean_pitch_rad},
          {"saturation", saturation},
          {"fitness", fitness}};
}

GaitTrialResult GaitTrialResult::from_json(const nlohmann::json& j) {
  GaitTrialResult r;
  r.fell = j.at("fell").get<bool>();
  r.speed_m_s = j.at("speed_m_s").get<double>();
  r.drift_deg_per_m = j.at("drift_deg_per_m").get<double>();
  r.tilt_rms_rad = j.at("tilt_rms_rad").get<double>();
  r.mean_pitch_rad = j.at("mean_pitch_rad").get<double>();
  r.saturation = j.at("saturation").get<double>();
  r.fitness = j.at("fitness").get<double>();
  return r;
}

namespace {

// The trial's commands and head targets, drawn from its own generator.
class TrialDriver {
 public:
  TrialDriver(const GaitFitnessParams& f, int k, const gait::GaitParams& p)
      : mixed_(k % 2 == 1),
        mixed_ticks_(mixed_ ? static_cast<int64_t>(f.mixed_s / p.tick_s) : 0),
        cycle_(p.cycle_ticks),
        rng_(f.seed * 1000003u + static_cast<uint64_t>(k)) {
    tilt_ = -0.6 * uniform01(rng_);  // a held head looks somewhere between ahead and down
    want_tilt_ = tilt_;
  }
  int64_t mf_from_tick() const { return mixed_ticks_; }
  runtime::MotionInput input(int64_t tick, int64_t utime) {
    runtime::MotionInput in;
    in.utime = utime;
    if (tick % cycle_ == 0) {
      auto c = gait::StepCommand::kMoveForward;
      if (tick < mixed_ticks_) c = static_cast<gait::StepCommand>(rng_() % gait::kNumStepCommands);
      in.command = runtime::StepCommandIn{utime, seq_++, c};
    }
    if (mixed_) {  // swept: a new target every 100 ticks, slewed at 1.5 rad/s
      if (tick % 100 == 0) {
        want_pan_ = -1.4 + 2.8 * uniform01(rng_);
        want_tilt_ = -1.2 * uniform01(rng_);
      }
      const double m = 1.5 * 0.008;
      pan_ += std::clamp(want_pan_ - pan_, -m, m);
      tilt_ += std::clamp(want_tilt_ - tilt_, -m, m);
    }
    in.head_rad = {tilt_, pan_, 0};
    return in;
  }

 private:
  bool mixed_;
  int64_t mixed_ticks_;
  int cycle_;
  std::mt19937_64 rng_;
  int32_t seq_ = 0;
  double tilt_ = 0, pan_ = 0, want_tilt_ = 0, want_pan_ = 0;
};

}  // namespace

GaitTrialResult run_gait_trial(const sim::RobotDescription& robot, const sim::WorldSpec& base_ws,
                               const gait::GaitParams& p, const GaitFitnessParams& f, int k) {
  GaitTrialResult r;
  runtime::MotionConfig mc;
  mc.gait = p;
  if (!mc.validate().empty()) {  // a gait that cannot stand cannot walk
    r.fell = true;
    r.fitness = f.fall_fitness;
    return r;
  }
  sim::WorldSpec ws = base_ws;
  ws.seed = f.seed + static_cast<uint64_t>(k);
  sim::World w(robot, ws);
  runtime::MotionNode node(mc);
  w.reset({0, 0, 0}, node.walk().stance_pose(), sim::Vec3(50, 50, 0));  // the ball far away
  TrialDriver driver(f, k, p);
  const int per_tick = sim::physics_steps_per_tick(ws.physics.step_s, p.tick_s);
  const auto ticks = static_cast<int64_t>(f.seconds / p.tick_s);
  const int64_t window = driver.mf_from_tick() + (ticks - driver.mf_from_tick()) / 2;
  double path = 0;
  runtime::HeadingUnwrap heading(0);
  double roll = 0, roll2 = 0, pitch = 0, pitch2 = 0;
  int64_t samples = 0;
  uint64_t saturated0 = 0, clipped = 0;
  for (int64_t tick = 0; tick < ticks; ++tick) {
    const runtime::MotionOutput out = node.step(driver.input(tick, w.utime()));
    w.set_targets(out.walk.joints);
    if (tick >= window) clipped += static_cast<uint64_t>(out.walk.clipped);
    if (tick == window) {
      saturated0 = w.servo_saturations();
      heading = runtime::HeadingUnwrap(w.truth().heading_rad);
    }
    for (int s = 0; s < per_tick; ++s) {
      const sim::Vec3 before = w.truth().body.translation();
      w.step();
      if (w.diverged())
        throw std::runtime_error("gait trial " + std::to_string(k) + ": the simulation diverged");
      const sim::Truth t = w.truth();
      if (t.fell) {
        r.fell = true;
        r.fitness = f.fall_fitness;
        return r;
      }
      if (tick < window) continue;
      const sim::Vec3 d = t.body.translation() - before;
      path += d.x() * std::cos(t.heading_rad) + d.y() * std::sin(t.heading_rad);
      heading.update(t.heading_rad);
      roll += t.roll_rad;
      roll2 += t.roll_rad * t.roll_rad;
      pitch += t.pitch_rad;
      pitch2 += t.pitch_rad * t.pitch_rad;
      ++samples;
    }
  }
  const double window_s = static_cast<double>(ticks - window) * p.tick_s;
  r.speed_m_s = path / window_s;
  r.drift_deg_per_m = std::fabs(heading.change_rad()) * 180 / M_PI / std::max(path, 0.05);
  if (samples > 0) {
    // Sway (roll and pitch about their means) and a lean to one side; the mean pitch is the
    // gait's design (stance.body_tilt_rad and the legs' lengths), not a fault.
    const double n = static_cast<double>(samples), mr = roll / n, mp = pitch / n;
    r.tilt_rms_rad = std::sqrt(std::max(0.0, roll2 / n - mr * mr) +
                               std::max(0.0, pitch2 / n - mp * mp) + mr * mr);
    r.mean_pitch_rad = mp;
  }
  const double joint_ticks = static_cast<double>(ticks - window) * sim::kNumJoints;
  r.saturation = samples > 0 ? static_cast<double>(clipped) / joint_ticks +
                                   static_cast<double>(w.servo_saturations() - saturated0) /
                                       (static_cast<double>(samples) * sim::kNumJoints)
                             : 0;
  r.fitness = r.speed_m_s * 1000 -
              f.drift_weight * std::max(0.0, r.drift_deg_per_m - f.drift_free_deg_per_m) -
              f.tilt_weight * std::max(0.0, r.tilt_rms_rad - f.tilt_free_rad) -
              f.saturation_weight * r.saturation;
  return r;
}

std::vector<std::string> PolicyGradientParams::validate() const {
  std::vector<std::string> e;
  if (policies < 2) e.push_back("pg.policies: expected at least 2");
  if (iterations < 1) e.push_back("pg.iterations: expected at least 1");
  if (!(eps > 0 && eps <= 0.5)) e.push_back("pg.eps: expected 0 < eps <= 0.5 (of a range)");
  if (!(step > 0 && step <= 1)) e.push_back("pg.step: expected 0 < step <= 1 (of a range)");
  return e;
}

PolicyGradient::PolicyGradient(const PolicyGradientParams& p, GeneSpace space, const Genes& start)
    : p_(p), space_(std::move(space)), rng_(p.seed), point_(start), best_(start) {}

GenerationStats PolicyGradient::step(const BatchFitness& fitness) {
  const size_t n = space_.size();
  std::vector<std::vector<int>> signs(static_cast<size_t>(p_.policies), std::vector<int>(n));
  std::vector<Genes> policies;
  for (auto& s : signs) {
    Genes g = point_;
    for (size_t j = 0; j < n; ++j) {
      s[j] = static_cast<int>(rng_() % 3) - 1;
      g[j] = std::clamp(g[j] + s[j] * p_.eps * (space_.hi[j] - space_.lo[j]), space_.lo[j],
                        space_.hi[j]);
    }
    policies.push_back(std::move(g));
  }
  const std::vector<double> f = fitness(policies, iteration_);
  if (f.size() != policies.size())
    throw std::invalid_argument("policy gradient: fitness of the wrong size");
  for (double v : f)
    if (!std::isfinite(v)) throw std::invalid_argument("policy gradient: a fitness is not finite");
  GenerationStats st;
  st.generation = iteration_;
  const auto best_it = std::max_element(f.begin(), f.end());
  st.best = *best_it;
  st.mean = std::accumulate(f.begin(), f.end(), 0.0) / static_cast<double>(f.size());
  if (st.best > best_fitness_) {
    best_fitness_ = st.best;
    best_ = policies[static_cast<size_t>(best_it - f.begin())];
  }
  // Per gene: the mean score of the policies that moved it down, not at all, up.
  std::vector<double> a(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    double sum[3] = {0, 0, 0};
    int count[3] = {0, 0, 0};
    for (size_t i = 0; i < policies.size(); ++i) {
      sum[signs[i][j] + 1] += f[i];
      ++count[signs[i][j] + 1];
    }
    if (count[0] == 0 || count[2] == 0) continue;
    const double down = sum[0] / count[0], up = sum[2] / count[2];
    const double same = count[1] > 0 ? sum[1] / count[1] : -HUGE_VAL;
    if (same > down && same > up) continue;
    a[j] = up - down;
  }
  const double norm = std::sqrt(std::inner_product(a.begin(), a.end(), a.begin(), 0.0));
  if (norm > 0) {
    Genes moved = point_;
    for (size_t j = 0; j < n; ++j)
      moved[j] = std::clamp(moved[j] + p_.step * a[j] / norm * (space_.hi[j] - space_.lo[j]),
                            space_.lo[j], space_.hi[j]);
    if (space_.ok(moved))
      point_ = std::move(moved);
    else
      ++st.rejected;  // the move breaks the genome: stay
  }
  ++iteration_;
  return st;
}

PolicyGradientState PolicyGradient::state() const {
  return {iteration_, point_, best_, best_fitness_, rng_text(rng_)};
}

void PolicyGradient::restore(const PolicyGradientState& s) {
  if (s.iteration < 0 || s.iteration > p_.iterations)
    throw std::invalid_argument("policy gradient state: iteration " + std::to_string(s.iteration) +
                                ": expected 0.." + std::to_string(p_.iterations));
  if (s.point.size() != space_.size() || s.best.size() != space_.size())
    throw std::invalid_argument("policy gradient state: point or best: expected " +
                                std::to_string(space_.size()) + " genes");
  rng_ = rng_from_text(s.rng, "policy gradient state");
  iteration_ = s.iteration;
  point_ = s.point;
  best_ = s.best;
  best_fitness_ = s.best_fitness;
}

}  // namespace quadfuzz::learning
