#include "quadfuzz/scenario/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <utility>

#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::scenario {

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
          {"w_alpha", w_alpha},
          {"dist_margin_mm", dist_margin_mm},
          {"theta_margin_deg", theta_margin_deg},
          {"alpha_margin_deg", alpha_margin_deg}};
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
    case TaskSpec::Kind::kDribble:
      return "dribble";
    case TaskSpec::Kind::kBlock:
      return "block";
    case TaskSpec::Kind::kIntercept:
      return "intercept";
    case TaskSpec::Kind::kPass:
      return "pass";
  }
  return "?";
}

const char* lockstep_only_reason(TaskSpec::Kind k) {
  switch (k) {
    case TaskSpec::Kind::kDribble:
      return "quadfuzz-robot has no Dribble FLC yet";
    case TaskSpec::Kind::kBlock:
    case TaskSpec::Kind::kIntercept:
    case TaskSpec::Kind::kPass:
      return "the distributed simulator does not judge it yet";
    case TaskSpec::Kind::kWalk:
    case TaskSpec::Kind::kAttack:
    case TaskSpec::Kind::kApproach:
      break;
  }
  return nullptr;
}

std::vector<std::string> FaultSpec::distributed_only_keys() const {
  std::vector<std::string> keys;
  const std::pair<const char*, double> rates[] = {{"bus_drop", bus_drop},
                                                  {"bus_duplicate", bus_duplicate},
                                                  {"bus_delay", bus_delay},
                                                  {"bus_reorder", bus_reorder}};
  for (const auto& [key, rate] : rates)
    if (rate > 0) keys.push_back(std::string("faults.") + key);
  if (pauses()) keys.emplace_back("faults.sim_pause_from_s");
  return keys;
}

std::optional<std::vector<sim::Beacon>> parse_landmark_table(const std::string& text,
                                                             const std::string& source,
                                                             const sim::FieldSpec& field,
                                                             std::vector<std::string>& errors) {
  config::ReadContext c;
  c.source = source;
  std::optional<toml::table> root = config::parse_toml(text, source, c.errors);
  std::vector<sim::Beacon> out;
  if (root) {
    const std::vector<std::pair<std::string, sim::Colour>> colours = {
        {"pink", sim::Colour::kPink},
        {"yellow", sim::Colour::kYellow},
        {"skyblue", sim::Colour::kSkyBlue}};
    const double hx = field.length_m / 2 + kLandmarkMarginM;
    const double hy = field.width_m / 2 + kLandmarkMarginM;
    const config::Schema schema = config::Schema().custom(
        "beacon", [&](const toml::node& n, const std::string& name, config::ReadContext& ctx) {
          const toml::array* list = n.as_array();
          if (!list || !list->is_array_of_tables()) {
            ctx.error(n, name, "expected [[beacon]] tables");
            return;
          }
          for (size_t i = 0; i < list->size(); ++i) {
            const toml::table& t = *(*list)[i].as_table();
            const std::string item = name + "[" + std::to_string(i + 1) + "]";
            sim::Beacon b;
            bool top = false, bottom = false, x = false, y = false;
            const size_t before = ctx.errors.size();
            config::Schema()
                .choice("top", b.top, colours)
                .choice("bottom", b.bottom, colours)
                .number("x_mm", b.x_m, -1e5, 1e5, "mm", 1e-3)
                .number("y_mm", b.y_m, -1e5, 1e5, "mm", 1e-3)
                .read(t, item, ctx);
            top = t.contains("top");
            bottom = t.contains("bottom");
            x = t.contains("x_mm");
            y = t.contains("y_mm");
            if (ctx.errors.size() != before) continue;
            if (!top || !bottom || !x || !y) {
              ctx.error(t, item, "expected top, bottom, x_mm and y_mm");
              continue;
            }
            if (b.top == b.bottom) {
              ctx.error(t, item,
                        "expected two different colours (top and bottom are both \"" +
                            colours[static_cast<size_t>(b.top)].first + "\")");
              continue;
            }
            if (std::fabs(b.x_m) > hx || std::fabs(b.y_m) > hy) {
              ctx.error(t, item,
                        "(" + std::to_string(std::lround(b.x_m * 1e3)) + ", " +
                            std::to_string(std::lround(b.y_m * 1e3)) +
                            ") mm is off the field (within " +
                            std::to_string(std::lround(kLandmarkMarginM * 1e3)) +
                            " mm of the lines: |x| <= " + std::to_string(std::lround(hx * 1e3)) +
                            ", |y| <= " + std::to_string(std::lround(hy * 1e3)) + " mm)");
              continue;
            }
            for (const sim::Beacon& o : out)
              if (o.top == b.top && o.bottom == b.bottom)
                ctx.error(t, item,
                          "the same colours as an earlier beacon (a beacon is known by them)");
            out.push_back(b);
          }
          if (out.size() > kMaxBeacons)
            ctx.error(n, name, "expected at most " + std::to_string(kMaxBeacons) + " beacons");
        });
    schema.read(*root, "", c);
  }
  errors.insert(errors.end(), c.errors.begin(), c.errors.end());
  if (!c.errors.empty()) return std::nullopt;
  return out;
}

namespace {

using config::Schema;
constexpr double kMm = 1e-3;  // the file's mm to the code's m

// Every key of a scenario file, each written once, bound to the field it fills.
Schema scenario_schema(Scenario& s, const std::string& base_dir) {
  sim::PhysicsSpec& p = s.world.physics;
  sim::BallSpec& b = s.world.ball;
  sim::CameraSpec& c = s.camera;
  TaskSpec& k = s.task;
  PayoffSpec& w = s.task.payoff;
  FaultSpec& f = s.faults;
  using Solver = sim::PhysicsSpec::Solver;
  Schema root;
  root.number("seconds", s.seconds, 1e-3, 3600, "s")
      .integer("seed", s.world.seed, 0, INT64_MAX)
      .path("model", s.model_path, base_dir)
      .table(
          "field",
          Schema()
              .custom("preset",
                      [&s](const toml::node& n, const std::string& name, config::ReadContext& ctx) {
                        const auto text = n.value<std::string>();
                        const auto preset =
                            text ? sim::FieldSpec::preset_named(*text) : std::nullopt;
                        if (preset)
                          s.world.field = *preset;
                        else
                          ctx.error(n, name, "expected \"legged2004\" or \"legged2005\"");
                      })
              .custom("landmarks",  // after the preset: its beacons replaced
                      [&s, base_dir](const toml::node& n, const std::string& name,
                                     config::ReadContext& ctx) {
                        const auto file = n.value<std::string>();
                        if (!file) {
                          ctx.error(n, name, "expected a path (string) to a landmark table");
                          return;
                        }
                        const std::string path =
                            (std::filesystem::path(base_dir) / *file).lexically_normal().string();
                        std::vector<std::string> errors;
                        std::optional<std::vector<sim::Beacon>> b;
                        if (const auto text = config::read_text_file(path, errors))
                          b = parse_landmark_table(*text, path, s.world.field, errors);
                        if (b) s.world.field.beacons = std::move(*b);
                        // "SCENARIO:LINE: field.landmarks: TABLE:LINE: ...": both files named.
                        for (const std::string& e : errors)
                          ctx.error(n, name, e);
                      }))
      .table("robot", Schema()
                          .number("x_mm", s.robot.x_m, -1e4, 1e4, "mm", kMm)
                          .number("y_mm", s.robot.y_m, -1e4, 1e4, "mm", kMm)
                          .degrees("heading_deg", s.robot.heading_rad, -360, 360))
      .table("ball", Schema()
                         .number("x_mm", s.ball.x(), -1e4, 1e4, "mm", kMm)
                         .number("y_mm", s.ball.y(), -1e4, 1e4, "mm", kMm)
                         .number("vx_mm_s", s.ball_velocity.x(), -1e4, 1e4, "mm/s", kMm)
                         .number("vy_mm_s", s.ball_velocity.y(), -1e4, 1e4, "mm/s", kMm)
                         .number("radius_m", b.radius_m, 0.01, 0.5, "m")
                         .number("mass_kg", b.mass_kg, 0.001, 5, "kg")
                         .number("ground_friction", b.ground_friction, 0, 10)
                         .number("rolling_friction", b.rolling_friction, 0, 1, "m")
                         .number("bounce", b.bounce, 0, 1)
                         .number("robot_friction", b.robot_friction, 0, 10))
      .table("physics",
             Schema()
                 .choice("solver", p.solver,
                         {{"quickstep", Solver::kQuickStep}, {"dantzig", Solver::kDantzig}})
                 .number("step_s", p.step_s, 1e-5, 0.02, "s")
                 .integer("quickstep_iterations", p.quickstep_iterations, 1, 1000)
                 .number("erp", p.erp, 0, 1)
                 .number("cfm", p.cfm, 0, 1)
                 .number("gravity_m_s2", p.gravity_m_s2, 0, 100, "m/s^2")
                 .number("paw_friction", p.paw_friction, 0, 10)
                 .number("body_friction", p.body_friction, 0, 10)
                 .number("contact_erp", p.contact_erp, 0, 1)
                 .number("contact_cfm", p.contact_cfm, 0, 1)
                 .number("servo_gain_1_s", p.servo_gain_1_s, 0, 1e4, "1/s"))
      .table("camera",
             Schema()
                 .number("focal_px", c.focal_px, 1, 1e4, "px")
                 .degrees("hfov_deg", c.hfov_rad, 1, 179)
                 .degrees("vfov_deg", c.vfov_rad, 1, 179)
                 .number("rate_hz", c.rate_hz, 1, 1000, "Hz")
                 .number("min_ball_px", c.min_ball_px, 0, 1000, "px")
                 .number("ball_px_sigma_rel", c.ball_px_sigma_rel, 0, 1)
                 .number("bearing_sigma_rad", c.bearing_sigma_rad, 0, 1, "rad")
                 .number("goal_bearing_sigma_rad", c.goal_bearing_sigma_rad, 0, 1, "rad")
                 .number("ball_dropout", c.ball_dropout, 0, 1, "(probability)")
                 .number("goal_dropout", c.goal_dropout, 0, 1, "(probability)")
                 .number("landmark_bearing_sigma_rad", c.landmark_bearing_sigma_rad, 0, 1, "rad")
                 .number("landmark_px_sigma_rel", c.landmark_px_sigma_rel, 0, 1)
                 .number("landmark_dropout", c.landmark_dropout, 0, 1, "(probability)")
                 .number("landmark_false_rate", c.landmark_false_rate, 0, 1, "(probability)")
                 .number("min_landmark_px", c.min_landmark_px, 0, 1000, "px")
                 .integer("line_columns", c.line_columns, 0, sim::CameraSpec::kMaxLineColumns)
                 .number("line_sigma_rad", c.line_sigma_rad, 0, 1, "rad")
                 .number("line_dropout", c.line_dropout, 0, 1, "(probability)")
                 .number("line_false_rate", c.line_false_rate, 0, 1, "(probability)")
                 .number("min_line_px", c.min_line_px, 0, 1000, "px")
                 .number("max_line_range_m", c.max_line_range_m, 0, 100, "m"))
      .table("task", Schema()
                         .choice("kind", k.kind,
                                 {{"walk", TaskSpec::Kind::kWalk},
                                  {"attack", TaskSpec::Kind::kAttack},
                                  {"approach", TaskSpec::Kind::kApproach},
                                  {"dribble", TaskSpec::Kind::kDribble},
                                  {"block", TaskSpec::Kind::kBlock},
                                  {"intercept", TaskSpec::Kind::kIntercept},
                                  {"pass", TaskSpec::Kind::kPass}})
                         .integer("max_steps", k.max_steps, 0, 100000)
                         .path("flc", k.flc_path, base_dir)
                         .integer("delay_steps", k.delay_steps, 0, 8)
                         .boolean("kickoffs", k.kickoffs)
                         .number("success_dist_mm", k.success_dist_m, 0, 1e4, "mm", kMm)
                         .degrees("success_theta_deg", k.success_theta_rad, 0, 180)
                         .degrees("success_alpha_deg", k.success_alpha_rad, 0, 180)
                         .degrees("unknown_goal_alpha_deg", k.unknown_goal_alpha_rad, -180, 180)
                         .number("target_x_mm", k.target_x_m, -1e4, 1e4, "mm", kMm)
                         .number("target_y_mm", k.target_y_m, -1e4, 1e4, "mm", kMm)
                         .number("target_radius_mm", k.target_radius_m, 1, 1e4, "mm", kMm)
                         .path("dribble_flc", k.dribble_flc_path, base_dir)
                         .path("shoot_flc", k.shoot_flc_path, base_dir)
                         .number("rest_speed_mm_s", k.rest_speed_m_s, 0, 1e4, "mm/s", kMm)
                         .number("rest_s", k.rest_s, 0, 60, "s")
                         .number("meet_radius_mm", k.meet_radius_m, 1, 1e4, "mm", kMm)
                         .number("release_mm", k.release_m, 0, 1e4, "mm", kMm))
      .table("payoff", Schema()
                           .choice("form", w.form,
                                   {{"paper", PayoffSpec::Form::kPaper},
                                    {"success", PayoffSpec::Form::kSuccess}})
                           .number("w1", w.w1, 0, 1e6)
                           .number("w2", w.w2, 0, 1e6)
                           .number("w3", w.w3, 0, 1e6)
                           .number("w4", w.w4, 0, 1e6)
                           .number("w5", w.w5, 0, 1e6)
                           .number("A_steps", w.A, 1, 1e6, "steps")
                           .number("B_deg", w.B, 1e-3, 360, "deg")
                           .number("C_deg", w.C, 1e-3, 360, "deg")
                           .number("bonus", w.bonus, 0, 1e6)
                           .number("w_early", w.w_early, 0, 1e6)
                           .number("w_dist", w.w_dist, 0, 1e6)
                           .number("w_theta", w.w_theta, 0, 1e6)
                           .number("w_alpha", w.w_alpha, 0, 1e6)
                           .number("dist_margin_mm", w.dist_margin_mm, 0, 1e4, "mm")
                           .number("theta_margin_deg", w.theta_margin_deg, 0, 90, "deg")
                           .number("alpha_margin_deg", w.alpha_margin_deg, 0, 90, "deg"))
      .table(
          "faults",
          Schema()
              .integer("seed", f.seed, 0, INT64_MAX)
              .number("vision_drop", f.vision_drop, 0, 1, "(probability)")
              .number("vision_duplicate", f.vision_duplicate, 0, 1, "(probability)")
              .number("vision_delay", f.vision_delay, 0, 1, "(probability)")
              .number("false_ball", f.false_ball, 0, 1, "(probability)")
              .number("vision_burst_every_s", f.vision_burst_every_s, 0, 3600, "s")
              .number("vision_burst_s", f.vision_burst_s, 0, 3600, "s")
              .custom("servo_joint",
                      [&f](const toml::node& n, const std::string& name, config::ReadContext& ctx) {
                        const auto v = n.value<std::string>();
                        for (const char* j : sim::kJointNames)
                          if (v && *v == j) {
                            f.servo_joint = *v;
                            return;
                          }
                        ctx.error(n, name, "expected a joint of the URDF (lf_j1 .. head_nod)");
                      })
              .choice("servo", f.servo,
                      {{"none", FaultSpec::Servo::kNone},
                       {"weak", FaultSpec::Servo::kWeak},
                       {"stuck", FaultSpec::Servo::kStuck},
                       {"dead", FaultSpec::Servo::kDead}})
              .number("servo_strength", f.servo_strength, 0, 1)
              .number("servo_from_s", f.servo_from_s, 0, 3600, "s")
              .number("controller_silent_from_s", f.controller_silent_from_s, 0, 3600, "s")
              .number("controller_silent_s", f.controller_silent_s, 0, 3600, "s")
              .number("bus_drop", f.bus_drop, 0, 1, "(probability)")
              .number("bus_duplicate", f.bus_duplicate, 0, 1, "(probability)")
              .number("bus_delay", f.bus_delay, 0, 1, "(probability)")
              .number("bus_delay_s", f.bus_delay_s, 0, 10, "s")
              .number("bus_reorder", f.bus_reorder, 0, 1, "(probability)")
              .number("sim_pause_from_s", f.sim_pause_from_s, 0, 3600, "s")
              .number("sim_pause_s", f.sim_pause_s, 0, 60, "s")
              .number("kidnap_at_s", f.kidnap_at_s, 0, 3600, "s")
              .number("kidnap_x_mm", f.kidnap_x_m, -1e4, 1e4, "mm", 1e-3)
              .number("kidnap_y_mm", f.kidnap_y_m, -1e4, 1e4, "mm", 1e-3)
              .degrees("kidnap_heading_deg", f.kidnap_heading_rad, -360, 360));
  return root;
}

}  // namespace

ScenarioLoad parse_scenario(const std::string& text, const std::string& source,
                            const std::string& base_dir, const std::string& default_model) {
  Scenario s;
  s.name = std::filesystem::path(source).stem().string();
  s.model_path = default_model;
  ScenarioLoad out;
  out.errors = config::read_toml(text, source, scenario_schema(s, base_dir));
  if (out.errors.empty())  // the keys are each in range; are the robot and the ball on the pitch?
    for (const std::string& e : sim::start_problems(s.world, s.robot, s.ball))
      out.errors.push_back(source + ": " + e);
  if (out.errors.empty() &&
      (s.faults.servo == FaultSpec::Servo::kNone) != s.faults.servo_joint.empty())
    out.errors.push_back(source + ": faults.servo_joint and faults.servo: give both or neither");
  if (out.errors.empty() && s.task.kind == TaskSpec::Kind::kDribble &&
      s.task.dribble_flc_path.empty())
    out.errors.push_back(source +
                         ": task.dribble_flc: expected the Dribble FLC's FLL file (task kind "
                         "\"dribble\"; config/dribble.fll is the hand-crafted one)");
  if (out.errors.empty() && !s.task.shoot_flc_path.empty() &&
      s.task.kind != TaskSpec::Kind::kAttack && s.task.kind != TaskSpec::Kind::kPass)
    out.errors.push_back(source +
                         ": task.shoot_flc: expected only with task kind \"attack\" or \"pass\" "
                         "(the paw kick's set-up), not \"" +
                         to_string(s.task.kind) + "\"");
  if (out.errors.empty() && s.task.kind == TaskSpec::Kind::kBlock && s.task.flc_path.empty())
    out.errors.push_back(source +
                         ": task.flc: expected the Block FLC's FLL file (task kind \"block\"; "
                         "config/block.fll is the hand-crafted one)");
  if (out.errors.empty()) out.scenario = std::move(s);
  return out;
}

localisation::FieldMap field_map(const sim::FieldSpec& f) {
  using localisation::Colour;
  using localisation::LandmarkKind;
  localisation::FieldMap m;
  m.length_m = f.length_m;
  m.width_m = f.width_m;
  auto colour = [](sim::Colour c) { return static_cast<Colour>(static_cast<int8_t>(c)); };
  for (const sim::Beacon& b : f.beacons)
    m.add({LandmarkKind::kBeacon, colour(b.top), colour(b.bottom), b.x_m, b.y_m,
           2 * f.beacon_band_m});
  m.add({LandmarkKind::kGoal, colour(f.opponent_goal), colour(f.opponent_goal), f.length_m / 2, 0,
         f.goal_width_m});
  m.add({LandmarkKind::kGoal, colour(f.own_goal), colour(f.own_goal), -f.length_m / 2, 0,
         f.goal_width_m});
  m.add_goal_posts(colour(f.opponent_goal), f.length_m / 2 + f.post_radius_m, f.goal_width_m,
                   f.goal_height_m);
  m.add_goal_posts(colour(f.own_goal), -f.length_m / 2 - f.post_radius_m, f.goal_width_m,
                   f.goal_height_m);
  // The lines as the simulator paints them.
  static_assert(sim::FieldSpec::kNumLineSegments <= localisation::FieldMap::kMaxLines);
  m.num_lines = 0;
  for (const sim::LineSegment& l : f.line_segments())
    m.lines[static_cast<size_t>(m.num_lines++)] = {l.x0, l.y0, l.x1, l.y1};
  m.circle_radius_m = f.centre_circle_radius_m;
  return m;
}

runtime::RobotConfig controller_config(const Scenario& s, const runtime::RobotConfig& base) {
  runtime::RobotConfig c = base;
  c.behavior.task = s.task.kind == TaskSpec::Kind::kApproach    ? behaviors::Task::kApproach
                    : s.task.kind == TaskSpec::Kind::kDribble   ? behaviors::Task::kDribble
                    : s.task.kind == TaskSpec::Kind::kBlock     ? behaviors::Task::kBlock
                    : s.task.kind == TaskSpec::Kind::kIntercept ? behaviors::Task::kIntercept
                    : s.task.kind == TaskSpec::Kind::kPass      ? behaviors::Task::kPass
                                                                : behaviors::Task::kAttack;
  // A goalie, and a robot to meet a rolling ball, look out for it first.
  if (s.task.kind == TaskSpec::Kind::kBlock || s.task.kind == TaskSpec::Kind::kIntercept)
    c.behavior.head.scan_far_first = true;
  c.behavior.target_x_m = s.task.target_x_m;
  c.behavior.target_y_m = s.task.target_y_m;
  c.delay_steps = s.task.delay_steps;
  return with_world_facts(s, std::move(c));
}

runtime::RobotConfig with_world_facts(const Scenario& s, runtime::RobotConfig c) {
  c.behavior.map.focal_px = s.camera.focal_px;
  c.behavior.map.ball_diameter_m = 2 * s.world.ball.radius_m;
  c.behavior.map.goal_width_m = s.world.field.goal_width_m;
  c.behavior.localiser.field = field_map(s.world.field);
  if (s.task.unknown_goal_alpha_rad)
    c.behavior.unknown_goal_alpha_deg = *s.task.unknown_goal_alpha_rad * 180 / M_PI;
  return c;
}

ScenarioLoad load_scenario(const std::string& path, const std::string& default_model) {
  ScenarioLoad out;
  if (const auto text = config::read_text_file(path, out.errors))
    return parse_scenario(*text, path, std::filesystem::path(path).parent_path().string(),
                          default_model);
  return out;
}

}  // namespace quadfuzz::scenario
