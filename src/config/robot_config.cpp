#include "quadfuzz/config/robot_config.hpp"

#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::config {
namespace {

// Every key of the robot's file, each written once, bound to the field it fills. Units are
// the code's (the key names them).
// A float field read as a number in [lo, hi] (the filter's parameters are single precision).
Schema::Reader unit_float(float& out, double lo, double hi) {
  return [&out, lo, hi](const toml::node& n, const std::string& name, ReadContext& c) {
    const std::optional<double> v = n.value<double>();
    if (!v || !(*v >= lo && *v <= hi)) {
      c.error(n, name,
              "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return;
    }
    out = static_cast<float>(*v);
  };
}

Schema robot_schema(runtime::RobotConfig& c) {
  behaviors::AttackerParams& a = c.behavior;
  behaviors::HeadParams& h = a.head;
  behaviors::LocalMapParams& m = a.map;
  behaviors::HeadGeometry& g = a.map.head;
  std::vector<std::pair<std::string, gait::StepCommand>> commands;
  for (int k = 0; k < gait::kNumStepCommands; ++k)
    commands.emplace_back(gait::to_string(static_cast<gait::StepCommand>(k)),
                          static_cast<gait::StepCommand>(k));
  Schema root;
  root.integer("settle_cycles", c.settle_cycles, 0, 100)
      .table("safety", Schema()
                           .degrees("tilt_guard_deg", c.tilt_guard_rad, 0, 90)
                           .choice("tilt_reaction", c.tilt_reaction, commands)
                           .integer("tilt_hold_steps", c.tilt_hold_steps, 1, 100)
                           .number("body_silence_s", c.body_silence_s, 0, 10, "s"))
      .table("localisation",
             Schema()
                 .boolean("enabled", a.localiser.enabled)
                 .integer("particles", a.localiser.filter.particles, 1,
                          localisation::ParticleFilter::kMaxParticles)
                 .custom("odo_sigma_rel", unit_float(a.localiser.filter.odo_sigma_rel, 0, 2))
                 .custom("odo_floor_m", unit_float(a.localiser.filter.odo_floor_m, 0, 1))
                 .custom("odo_floor_rad", unit_float(a.localiser.filter.odo_floor_rad, 0, 1))
                 .custom("bearing_sigma_rad",
                         unit_float(a.localiser.filter.bearing_sigma_rad, 1e-4, 1))
                 .custom("range_sigma_rel", unit_float(a.localiser.filter.range_sigma_rel, 1e-3, 2))
                 .custom("outlier", unit_float(a.localiser.filter.outlier, 0, 1))
                 .custom("lost_likelihood", unit_float(a.localiser.filter.lost_likelihood, 0, 1))
                 .custom("max_reset", unit_float(a.localiser.filter.max_reset, 0, 1))
                 .boolean("reset_from_posts", a.localiser.filter.reset_from_posts)
                 .boolean("goal_ranges", a.localiser.goal_ranges)
                 .boolean("goal_posts", a.localiser.goal_posts)
                 .boolean("lines", a.localiser.lines)
                 .custom("line_sigma_m", unit_float(a.localiser.filter.line_sigma_m, 1e-3, 2))
                 .custom("line_sigma_per_m", unit_float(a.localiser.filter.line_sigma_per_m, 0, 2))
                 .custom("line_outlier", unit_float(a.localiser.filter.line_outlier, 1e-3, 1))
                 .integer("max_line_points", a.localiser.filter.max_line_points, 0, 16)
                 .integer("min_line_points", a.localiser.filter.min_line_points, 0, 16)
                 .integer("line_after_fits", a.localiser.filter.line_after_fits, 0, 100000)
                 .custom("line_gate_m", unit_float(a.localiser.filter.line_gate_m, 0, 100))
                 .number("max_line_range_m", a.localiser.max_line_range_m, 0, 10, "m")
                 .number("turn_per_sideways_rad_m", a.localiser.turn_per_sideways_rad_m, -10, 10,
                         "rad/m")
                 .integer("seed", a.localiser.filter.seed, 0, INT64_MAX))
      .table("attacker",
             Schema()
                 .number("ball_lost_s", a.ball_lost_s, 0, 60, "s")
                 .number("ball_found_s", a.ball_found_s, 0, 60, "s")
                 .number("near_m", a.near_m, 0, 10, "m")
                 .number("far_m", a.far_m, 0, 10, "m")
                 .number("facing_ball_deg", a.facing_ball_deg, 0, 180, "deg")
                 .number("aligned_deg", a.aligned_deg, 0, 180, "deg")
                 .number("aim_margin_m", a.aim_margin_m, -1, 10, "m")
                 .number("aim_min_deg", a.aim_min_deg, 0, 180, "deg")
                 .integer("kick_steps", a.kick_steps, 1, 100)
                 .integer("stand_hand_over_steps", a.stand_hand_over_steps, 0, 1000)
                 .integer("far_stand_turn_steps", a.far_stand_turn_steps, 0, 1000)
                 .number("far_stand_walk_deg", a.far_stand_walk_deg, 0, 180, "deg")
                 .number("sprint_beyond_m", a.sprint_beyond_m, 0, 100, "m")
                 .number("sprint_within_deg", a.sprint_within_deg, 0, 180, "deg")
                 .boolean("shoot_by_pose", a.shoot_by_pose)
                 .number("corner_depth_m", a.corner_depth_m, 0, 3, "m")
                 .number("shoot_within_m", a.shoot_within_m, 0, 20, "m")
                 .number("corner_back_m", a.corner_back_m, 0, 3, "m")
                 .number("orbit_off_line_m", a.orbit_off_line_m, 0, 3, "m")
                 .boolean("kick_leaves_corner", a.kick_leaves_corner)
                 .boolean("predict_pending", a.predict_pending)
                 .boolean("predict_flc", a.predict_flc)
                 .number("pending_gain", a.pending_gain, 0, 2)
                 .number("unknown_goal_alpha_deg", a.unknown_goal_alpha_deg, -180, 180, "deg")
                 .number("vision_timeout_s", a.vision_timeout_s, 0, 60, "s")
                 .number("glance_within_m", a.glance_within_m, 0, 10, "m")
                 .number("glance_goal_age_s", a.glance_goal_age_s, 0, 600, "s")
                 .number("glance_max_s", a.glance_max_s, 0, 60, "s")
                 .number("glance_min_s", a.glance_min_s, 0, 60, "s")
                 .number("glance_search_s", a.glance_search_s, 0, 60, "s")
                 .number("landmark_glance_after_s", a.landmark_glance_after_s, 0, 600, "s")
                 .number("landmark_glance_sigma_m", a.landmark_glance_sigma_m, 0, 100, "m")
                 .number("landmark_glance_beyond_m", a.landmark_glance_beyond_m, 0, 10, "m")
                 .number("landmark_glance_max_s", a.landmark_glance_max_s, 0, 60, "s")
                 .boolean("landmark_glance_beacons", a.landmark_glance_beacons))
      .table("look_for_ball",
             Schema()
                 .number("scan_before_turn_s", a.look.scan_before_turn_s, 0, 60, "s")
                 .number("too_close_m", a.look.too_close_m, 0, 10, "m")
                 .number("back_off_s", a.look.back_off_s, 0, 60, "s")
                 .boolean("back_off_close_scan", a.look.back_off_close_scan)
                 .number("glimpse_look_s", a.look.glimpse_look_s, 0, 60, "s")
                 .number("near_search_within_m", a.look.near_search_within_m, 0, 100, "m"))
      .table("align_to_goal",
             Schema()
                 .number("face_ball_deg", a.align.face_ball_deg, 0, 180, "deg")
                 .number("close_in_m", a.align.close_in_m, 0, 10, "m")
                 .number("back_off_m", a.align.back_off_m, 0, 10, "m")
                 .number("reverse_after_s", a.align.reverse_after_s, 0, 60, "s")
                 .number("reverse_progress_deg", a.align.reverse_progress_deg, 0, 180, "deg"))
      .table("kick", Schema()
                         .number("steer_deg", a.kick.steer_deg, 0, 180, "deg")
                         .boolean("paw", a.kick.paw)
                         .number("paw_setup_m", a.kick.paw_setup_m, 0, 5, "m")
                         .integer("paw_stand_steps", a.kick.paw_stand_steps, 0, 100)
                         .number("paw_x_min_m", a.kick.paw_x_min_m, 0, 1, "m")
                         .number("paw_x_max_m", a.kick.paw_x_max_m, 0, 1, "m")
                         .number("paw_y_min_m", a.kick.paw_y_min_m, 0, 1, "m")
                         .number("paw_y_max_m", a.kick.paw_y_max_m, 0, 1, "m")
                         .number("paw_aim_deg", a.kick.paw_aim_deg, 0, 180, "deg")
                         .integer("paw_wait_steps", a.kick.paw_wait_steps, 0, 100)
                         .integer("paw_setup_steps", a.kick.paw_setup_steps, 0, 100))
      .table("block", Schema()
                          .number("min_closing_m_s", a.block.min_closing_m_s, 0, 10, "m/s")
                          .number("never_s", a.block.never_s, 0.1, 600, "s")
                          .number("max_cross_m", a.block.max_cross_m, 0.01, 10, "m"))
      .table("intercept",
             Schema()
                 .number("min_speed_m_s", a.intercept.min_speed_m_s, 0, 10, "m/s")
                 .number("min_speed_se", a.intercept.min_speed_se, 0, 100)
                 .number("walk_speed_m_s", a.intercept.walk_speed_m_s, 0.01, 10, "m/s")
                 .number("ball_decel_m_s2", a.intercept.ball_decel_m_s2, 0, 100, "m/s^2")
                 .number("max_lead_s", a.intercept.max_lead_s, 0, 60, "s")
                 .number("lead_step_s", a.intercept.lead_step_s, 0.01, 10, "s"))
      .table("head", Schema()
                         .number("scan_period_s", h.scan_period_s, 0.1, 60, "s")
                         .number("scan_pan_rad", h.scan_pan_rad, 0, 3.2, "rad")
                         .number("scan_tilt_near_rad", h.scan_tilt_near_rad, -3.2, 3.2, "rad")
                         .number("scan_tilt_far_rad", h.scan_tilt_far_rad, -3.2, 3.2, "rad")
                         .number("scan_close_pan_rad", h.scan_close_pan_rad, 0, 3.2, "rad")
                         .number("scan_tilt_close_rad", h.scan_tilt_close_rad, -3.2, 3.2, "rad")
                         .number("max_rate_rad_s", h.max_rate_rad_s, 0.01, 100, "rad/s")
                         .number("min_tilt_rad", h.min_tilt_rad, -3.2, 3.2, "rad")
                         .number("max_tilt_rad", h.max_tilt_rad, -3.2, 3.2, "rad")
                         .number("max_pan_rad", h.max_pan_rad, 0, 3.2, "rad")
                         .boolean("scan_far_first", h.scan_far_first))
      .table("map", Schema()
                        .number("ball_diameter_m", m.ball_diameter_m, 0.001, 1, "m")
                        .number("goal_width_m", m.goal_width_m, 0.01, 10, "m")
                        .number("focal_px", m.focal_px, 1, 1e4, "px")
                        .number("ball_gain", m.ball_gain, 0, 1)
                        .number("goal_gain", m.goal_gain, 0, 1)
                        .number("ball_forget_s", m.ball_forget_s, 0, 600, "s")
                        .number("goal_forget_s", m.goal_forget_s, 0, 600, "s")
                        .number("ball_z_m", m.ball_z_m, -1, 1, "m")
                        .number("velocity_window_s", m.velocity_window_s, 0.01, 10, "s")
                        .integer("velocity_min_sightings", m.velocity_min_sightings, 3,
                                 behaviors::LocalMap::kSightings)
                        .number("velocity_min_span_s", m.velocity_min_span_s, 0.01, 10, "s")
                        .choice("odometry", m.odometry,
                                {{"commanded", behaviors::MapOdometry::kCommanded},
                                 {"stance", behaviors::MapOdometry::kStance}})
                        .number("push_x_m", m.push_x_m, 0, 1, "m")
                        .number("push_half_width_m", m.push_half_width_m, 0, 1, "m"))
      .table("head_geometry", Schema()
                                  .number("neck_x_m", g.neck_x_m, -1, 1, "m")
                                  .number("neck_z_m", g.neck_z_m, -1, 1, "m")
                                  .number("pan_z_m", g.pan_z_m, -1, 1, "m")
                                  .number("camera_x_m", g.camera_x_m, -1, 1, "m")
                                  .number("camera_z_m", g.camera_z_m, -1, 1, "m"));
  return root;
}

// What one key's range cannot say: pairs that must be ordered.
void check_pairs(const runtime::RobotConfig& c, const std::string& source,
                 std::vector<std::string>& errors) {
  const behaviors::AttackerParams& a = c.behavior;
  auto below = [&](const char* lo_name, double lo, const char* hi_name, double hi) {
    if (!(lo < hi))
      errors.push_back(source + ": " + lo_name + " (" + std::to_string(lo) + ") must be below " +
                       hi_name + " (" + std::to_string(hi) + ")");
  };
  below("attacker.near_m", a.near_m, "attacker.far_m", a.far_m);
  below("attacker.glance_min_s", a.glance_min_s, "attacker.glance_max_s", a.glance_max_s);
  below("align_to_goal.back_off_m", a.align.back_off_m, "align_to_goal.close_in_m",
        a.align.close_in_m);
  below("head.min_tilt_rad", a.head.min_tilt_rad, "head.max_tilt_rad", a.head.max_tilt_rad);
}

}  // namespace

RobotConfigLoad parse_robot_config(const std::string& text, const std::string& source,
                                   const runtime::RobotConfig& base) {
  runtime::RobotConfig c = base;
  RobotConfigLoad out;
  out.errors = read_toml(text, source, robot_schema(c));
  if (out.errors.empty()) check_pairs(c, source, out.errors);
  if (out.errors.empty())
    for (const std::string& e : c.validate())
      out.errors.push_back(source + ": " + e);
  if (out.errors.empty()) out.config = c;
  return out;
}

std::vector<std::string> robot_config_keys() {
  runtime::RobotConfig c;
  return robot_schema(c).keys();
}

RobotConfigLoad load_robot_config(const std::string& path, const runtime::RobotConfig& base) {
  RobotConfigLoad out;
  if (const auto text = read_text_file(path, out.errors))
    return parse_robot_config(*text, path, base);
  return out;
}

}  // namespace quadfuzz::config
