#include "quadfuzz/sim/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "quadfuzz/sim/toml_text.hpp"

namespace quadfuzz::sim {
namespace {

struct Reader {
  std::string source;
  std::vector<std::string> errors;

  std::string where(const toml::node& n) const { return toml_where(source, n); }

  // Every key of `table` must be one of `known`.
  void only(const toml::table& table, const std::string& section,
            std::initializer_list<const char*> known) {
    for (const auto& [key, node] : table) {
      bool ok = false;
      for (const char* k : known)
        ok = ok || key.str() == k;
      if (!ok) {
        std::string list;
        for (const char* k : known)
          list += std::string(list.empty() ? "" : ", ") + k;
        errors.push_back(where(node) + ": " + (section.empty() ? "" : section + ".") +
                         std::string(key.str()) + ": unknown key (expected one of " + list + ")");
      }
    }
  }

  // A number (integer or float) in [lo, hi]; absent keys keep `out`.
  void number(const toml::table& t, const std::string& section, const char* key, double& out,
              double lo, double hi, const char* unit) {
    const toml::node* n = t.get(key);
    if (!n) return;
    std::optional<double> v = n->value<double>();
    const std::string name = (section.empty() ? "" : section + ".") + key;
    if (!v || !std::isfinite(*v) || *v < lo || *v > hi) {
      std::ostringstream os;
      os << where(*n) << ": " << name << ": expected a number in [" << lo << ", " << hi << "]"
         << (unit[0] ? " " : "") << unit;
      errors.push_back(os.str());
      return;
    }
    out = *v;
  }

  void integer(const toml::table& t, const std::string& section, const char* key, int64_t& out,
               int64_t lo, int64_t hi) {
    const toml::node* n = t.get(key);
    if (!n) return;
    const std::optional<int64_t> v = n->value_exact<int64_t>();
    if (!v || *v < lo || *v > hi) {
      errors.push_back(where(*n) + ": " + section + (section.empty() ? "" : ".") + key +
                       ": expected an integer in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
      return;
    }
    out = *v;
  }

  const toml::table* section(const toml::table& root, const char* name) {
    const toml::node* n = root.get(name);
    if (!n) return nullptr;
    if (!n->is_table()) {
      errors.push_back(where(*n) + ": " + name + ": expected a table ([" + name + "])");
      return nullptr;
    }
    return n->as_table();
  }
};

}  // namespace

std::vector<std::pair<std::string, double>> PayoffSpec::fields() const {
  return {{"form", form == Form::kSuccess ? 1.0 : 0.0},
          {"w1", w1},
          {"w2", w2},
          {"w3", w3},
          {"w4", w4},
          {"w5", w5},
          {"A", A},
          {"B", B},
          {"C", C},
          {"bonus", bonus},
          {"w_early", w_early},
          {"w_dist", w_dist},
          {"w_theta", w_theta},
          {"w_alpha", w_alpha}};
}

const char* to_string(PayoffSpec::Form f) {
  return f == PayoffSpec::Form::kSuccess ? "success" : "paper";
}

std::vector<std::string> PayoffSpec::validate() const {
  std::vector<std::string> errors;
  for (const auto& [name, value] : fields()) {
    if (name == "form") continue;
    const bool positive = name == "A" || name == "B" || name == "C";  // else non-negative
    if (!std::isfinite(value) || value < 0 || (positive && value == 0))
      errors.push_back("payoff." + name + ": expected a finite number " +
                       (positive ? "> 0" : ">= 0") + ", got " + std::to_string(value));
  }
  return errors;
}

const char* to_string(TaskSpec::Kind k) {
  switch (k) {
    case TaskSpec::Kind::kWalk:
      return "walk";
    case TaskSpec::Kind::kAttack:
      return "attack";
    case TaskSpec::Kind::kApproach:
      return "approach";
  }
  return "?";
}

ScenarioLoad parse_scenario(const std::string& text, const std::string& source,
                            const std::string& base_dir, const std::string& default_model) {
  ScenarioLoad out;
  const std::optional<toml::table> parsed = parse_toml(text, source, out.errors);
  if (!parsed) return out;
  const toml::table& root = *parsed;
  Reader r;
  r.source = source;
  Scenario s;
  s.name = std::filesystem::path(source).stem().string();
  s.model_path = default_model;
  r.only(root, "",
         {"seconds", "seed", "model", "field", "robot", "ball", "physics", "camera", "task",
          "payoff"});
  r.number(root, "", "seconds", s.seconds, 1e-3, 3600, "s");
  int64_t seed = static_cast<int64_t>(s.world.seed);
  r.integer(root, "", "seed", seed, 0, INT64_MAX);
  s.world.seed = static_cast<uint64_t>(seed);
  if (const toml::node* m = root.get("model")) {
    if (auto v = m->value<std::string>())
      s.model_path = (std::filesystem::path(base_dir) / *v).lexically_normal().string();
    else
      r.errors.push_back(r.where(*m) + ": model: expected a path (string)");
  }
  if (const toml::table* f = r.section(root, "field")) {
    r.only(*f, "field", {"preset"});
    if (const toml::node* p = f->get("preset")) {
      const auto name = p->value<std::string>();
      const auto preset = name ? FieldSpec::preset_named(*name) : std::nullopt;
      if (preset)
        s.world.field = *preset;
      else
        r.errors.push_back(r.where(*p) +
                           ": field.preset: expected \"legged2004\" or \"legged2005\"");
    }
  }
  if (const toml::table* t = r.section(root, "robot")) {
    r.only(*t, "robot", {"x_mm", "y_mm", "heading_deg"});
    double x = s.robot.x_m * 1e3, y = s.robot.y_m * 1e3, h = s.robot.heading_rad * 180 / M_PI;
    r.number(*t, "robot", "x_mm", x, -1e4, 1e4, "mm");
    r.number(*t, "robot", "y_mm", y, -1e4, 1e4, "mm");
    r.number(*t, "robot", "heading_deg", h, -360, 360, "deg");
    s.robot = {x / 1e3, y / 1e3, h * M_PI / 180};
  }
  if (const toml::table* t = r.section(root, "ball")) {
    r.only(*t, "ball",
           {"x_mm", "y_mm", "radius_m", "mass_kg", "ground_friction", "rolling_friction", "bounce",
            "robot_friction"});
    double x = s.ball.x() * 1e3, y = s.ball.y() * 1e3;
    r.number(*t, "ball", "x_mm", x, -1e4, 1e4, "mm");
    r.number(*t, "ball", "y_mm", y, -1e4, 1e4, "mm");
    s.ball = Vec3(x / 1e3, y / 1e3, 0);
    BallSpec& b = s.world.ball;
    r.number(*t, "ball", "radius_m", b.radius_m, 0.01, 0.5, "m");
    r.number(*t, "ball", "mass_kg", b.mass_kg, 0.001, 5, "kg");
    r.number(*t, "ball", "ground_friction", b.ground_friction, 0, 10, "");
    r.number(*t, "ball", "rolling_friction", b.rolling_friction, 0, 1, "m");
    r.number(*t, "ball", "bounce", b.bounce, 0, 1, "");
    r.number(*t, "ball", "robot_friction", b.robot_friction, 0, 10, "");
  }
  if (const toml::table* t = r.section(root, "physics")) {
    r.only(*t, "physics",
           {"solver", "step_s", "quickstep_iterations", "erp", "cfm", "gravity_m_s2",
            "paw_friction", "body_friction", "contact_erp", "contact_cfm", "servo_gain_1_s"});
    PhysicsSpec& p = s.world.physics;
    if (const toml::node* n = t->get("solver")) {
      const auto name = n->value<std::string>();
      if (name && *name == "quickstep")
        p.solver = PhysicsSpec::Solver::kQuickStep;
      else if (name && *name == "dantzig")
        p.solver = PhysicsSpec::Solver::kDantzig;
      else
        r.errors.push_back(r.where(*n) + ": physics.solver: expected \"quickstep\" or \"dantzig\"");
    }
    r.number(*t, "physics", "step_s", p.step_s, 1e-5, 0.02, "s");
    int64_t it = p.quickstep_iterations;
    r.integer(*t, "physics", "quickstep_iterations", it, 1, 1000);
    p.quickstep_iterations = static_cast<int>(it);
    r.number(*t, "physics", "erp", p.erp, 0, 1, "");
    r.number(*t, "physics", "cfm", p.cfm, 0, 1, "");
    r.number(*t, "physics", "gravity_m_s2", p.gravity_m_s2, 0, 100, "m/s^2");
    r.number(*t, "physics", "paw_friction", p.paw_friction, 0, 10, "");
    r.number(*t, "physics", "body_friction", p.body_friction, 0, 10, "");
    r.number(*t, "physics", "contact_erp", p.contact_erp, 0, 1, "");
    r.number(*t, "physics", "contact_cfm", p.contact_cfm, 0, 1, "");
    r.number(*t, "physics", "servo_gain_1_s", p.servo_gain_1_s, 0, 1e4, "1/s");
  }
  if (const toml::table* t = r.section(root, "camera")) {
    r.only(*t, "camera",
           {"focal_px", "hfov_deg", "vfov_deg", "rate_hz", "min_ball_px", "ball_px_sigma_rel",
            "bearing_sigma_rad", "goal_bearing_sigma_rad", "ball_dropout", "goal_dropout"});
    CameraSpec& c = s.camera;
    double hfov = c.hfov_rad * 180 / M_PI, vfov = c.vfov_rad * 180 / M_PI;
    r.number(*t, "camera", "focal_px", c.focal_px, 1, 1e4, "px");
    r.number(*t, "camera", "hfov_deg", hfov, 1, 179, "deg");
    r.number(*t, "camera", "vfov_deg", vfov, 1, 179, "deg");
    c.hfov_rad = hfov * M_PI / 180;
    c.vfov_rad = vfov * M_PI / 180;
    r.number(*t, "camera", "rate_hz", c.rate_hz, 1, 1000, "Hz");
    r.number(*t, "camera", "min_ball_px", c.min_ball_px, 0, 1000, "px");
    r.number(*t, "camera", "ball_px_sigma_rel", c.ball_px_sigma_rel, 0, 1, "");
    r.number(*t, "camera", "bearing_sigma_rad", c.bearing_sigma_rad, 0, 1, "rad");
    r.number(*t, "camera", "goal_bearing_sigma_rad", c.goal_bearing_sigma_rad, 0, 1, "rad");
    r.number(*t, "camera", "ball_dropout", c.ball_dropout, 0, 1, "(probability)");
    r.number(*t, "camera", "goal_dropout", c.goal_dropout, 0, 1, "(probability)");
  }
  if (const toml::table* t = r.section(root, "task")) {
    r.only(*t, "task",
           {"kind", "max_steps", "flc", "delay_steps", "success_dist_mm", "success_theta_deg",
            "success_alpha_deg", "unknown_goal_alpha_deg"});
    TaskSpec& k = s.task;
    if (const toml::node* n = t->get("kind")) {
      const auto v = n->value<std::string>();
      if (v && *v == "walk")
        k.kind = TaskSpec::Kind::kWalk;
      else if (v && *v == "attack")
        k.kind = TaskSpec::Kind::kAttack;
      else if (v && *v == "approach")
        k.kind = TaskSpec::Kind::kApproach;
      else
        r.errors.push_back(r.where(*n) +
                           ": task.kind: expected \"walk\", \"attack\" or \"approach\"");
    }
    int64_t steps = k.max_steps, delay = k.delay_steps;
    r.integer(*t, "task", "max_steps", steps, 0, 100000);
    r.integer(*t, "task", "delay_steps", delay, 0, 8);
    k.max_steps = static_cast<int>(steps);
    k.delay_steps = static_cast<int>(delay);
    if (const toml::node* n = t->get("flc")) {
      if (auto v = n->value<std::string>())
        k.flc_path = (std::filesystem::path(base_dir) / *v).lexically_normal().string();
      else
        r.errors.push_back(r.where(*n) + ": task.flc: expected a path (string)");
    }
    double dist = k.success_dist_m * 1e3, th = k.success_theta_rad * 180 / M_PI,
           al = k.success_alpha_rad * 180 / M_PI;
    r.number(*t, "task", "success_dist_mm", dist, 0, 1e4, "mm");
    r.number(*t, "task", "success_theta_deg", th, 0, 180, "deg");
    r.number(*t, "task", "success_alpha_deg", al, 0, 180, "deg");
    k.success_dist_m = dist / 1e3;
    k.success_theta_rad = th * M_PI / 180;
    k.success_alpha_rad = al * M_PI / 180;
    double unknown = k.unknown_goal_alpha_rad * 180 / M_PI;
    r.number(*t, "task", "unknown_goal_alpha_deg", unknown, -180, 180, "deg");
    k.unknown_goal_alpha_rad = unknown * M_PI / 180;
  }
  if (const toml::table* t = r.section(root, "payoff")) {
    r.only(*t, "payoff",
           {"form", "w1", "w2", "w3", "w4", "w5", "A_steps", "B_deg", "C_deg", "bonus", "w_early",
            "w_dist", "w_theta", "w_alpha"});
    PayoffSpec& p = s.task.payoff;
    if (const toml::node* n = t->get("form")) {
      const auto v = n->value<std::string>();
      if (v && *v == "paper")
        p.form = PayoffSpec::Form::kPaper;
      else if (v && *v == "success")
        p.form = PayoffSpec::Form::kSuccess;
      else
        r.errors.push_back(r.where(*n) + ": payoff.form: expected \"paper\" or \"success\"");
    }
    r.number(*t, "payoff", "w1", p.w1, 0, 1e6, "");
    r.number(*t, "payoff", "w2", p.w2, 0, 1e6, "");
    r.number(*t, "payoff", "w3", p.w3, 0, 1e6, "");
    r.number(*t, "payoff", "w4", p.w4, 0, 1e6, "");
    r.number(*t, "payoff", "w5", p.w5, 0, 1e6, "");
    r.number(*t, "payoff", "A_steps", p.A, 1, 1e6, "steps");
    r.number(*t, "payoff", "B_deg", p.B, 1e-3, 360, "deg");
    r.number(*t, "payoff", "C_deg", p.C, 1e-3, 360, "deg");
    r.number(*t, "payoff", "bonus", p.bonus, 0, 1e6, "");
    r.number(*t, "payoff", "w_early", p.w_early, 0, 1e6, "");
    r.number(*t, "payoff", "w_dist", p.w_dist, 0, 1e6, "");
    r.number(*t, "payoff", "w_theta", p.w_theta, 0, 1e6, "");
    r.number(*t, "payoff", "w_alpha", p.w_alpha, 0, 1e6, "");
  }
  out.errors = std::move(r.errors);
  if (out.errors.empty()) out.scenario = std::move(s);
  return out;
}

ScenarioLoad load_scenario(const std::string& path, const std::string& default_model) {
  std::ifstream f(path);
  if (!f) return {std::nullopt, {path + ": cannot open for reading"}};
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_scenario(ss.str(), path, std::filesystem::path(path).parent_path().string(),
                        default_model);
}

}  // namespace quadfuzz::sim
