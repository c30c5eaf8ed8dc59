#include "quadfuzz/config/gait_config.hpp"

#include <charconv>
#include <sstream>

#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::config {
namespace {

// Every key of the gait's file, each written once, bound to the field it fills; units are
// the code's (the key names them). The ranges are what a small quadruped can mean; the
// engine's own check (GaitParams::validate, then WalkEngine::check for reachability) follows.
Schema gait_schema(gait::GaitParams& p) {
  Schema root;
  root.integer("cycle_ticks", p.cycle_ticks, 4, 1000)
      .choice("pattern", p.pattern,
              {{"trot", gait::GaitPattern::kTrot}, {"walk", gait::GaitPattern::kWalk}})
      .number("duty", p.duty, 0, 1)
      .table("stance", Schema()
                           .number("height_m", p.stance_height_m, 0, 0.5, "m")
                           .number("body_tilt_rad", p.body_tilt_rad, -0.5, 0.5, "rad")
                           .number("front_dx_m", p.home_dx_front_m, -0.2, 0.2, "m")
                           .number("hind_dx_m", p.home_dx_hind_m, -0.2, 0.2, "m")
                           .number("dy_m", p.home_dy_m, -0.2, 0.2, "m")
                           .number("step_height_m", p.step_height_m, 0, 0.2, "m"))
      .table("commands", Schema()
                             .number("forward_m_s", p.forward_m_s, 0, 2, "m/s")
                             .number("backward_m_s", p.backward_m_s, 0, 2, "m/s")
                             .number("sideways_m_s", p.sideways_m_s, 0, 2, "m/s")
                             .number("turn_rad_s", p.turn_rad_s, 0, 10, "rad/s")
                             .number("arc_forward_m_s", p.arc_forward_m_s, 0, 2, "m/s")
                             .number("arc_turn_rad_s", p.arc_turn_rad_s, 0, 10, "rad/s")
                             .number("forward_trim_rad_s", p.forward_trim_rad_s, -0.5, 0.5, "rad/s")
                             .number("sprint_m_s", p.sprint_m_s, 0, 2, "m/s"))
      .table("limits", Schema()
                           .number("max_vx_m_s", p.max_vx_m_s, 0, 2, "m/s")
                           .number("max_vy_m_s", p.max_vy_m_s, 0, 2, "m/s")
                           .number("max_yaw_rad_s", p.max_yaw_rad_s, 0, 10, "rad/s")
                           .number("max_stroke_m", p.max_stroke_m, 0, 0.5, "m"))
      .table("blending", Schema()
                             .number("max_dv_m_s", p.max_dv_m_s, 0, 2, "m/s")
                             .number("max_dyaw_rad_s", p.max_dyaw_rad_s, 0, 10, "rad/s"))
      .table("kick", Schema()
                         .integer("shift_ticks", p.kick.shift_ticks, 1, 250)
                         .integer("lift_ticks", p.kick.lift_ticks, 1, 250)
                         .integer("strike_ticks", p.kick.strike_ticks, 1, 250)
                         .integer("hold_ticks", p.kick.hold_ticks, 1, 250)
                         .integer("lower_ticks", p.kick.lower_ticks, 1, 250)
                         .integer("unshift_ticks", p.kick.unshift_ticks, 1, 250)
                         .number("shift_x_m", p.kick.shift_x_m, -0.1, 0.1, "m")
                         .number("shift_y_m", p.kick.shift_y_m, -0.1, 0.1, "m")
                         .number("windup_x_m", p.kick.windup_x_m, -0.3, 0.3, "m")
                         .number("lift_z_m", p.kick.lift_z_m, 0, 0.2, "m")
                         .number("strike_x_m", p.kick.strike_x_m, -0.3, 0.3, "m")
                         .number("strike_z_m", p.kick.strike_z_m, 0, 0.2, "m")
                         .number("paw_y_m", p.kick.paw_y_m, 0, 0.2, "m"));
  return root;
}

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  // TOML floats need a point or an exponent.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

GaitLoad parse_gait_params(const std::string& text, const std::string& source,
                           const gait::GaitParams& base) {
  gait::GaitParams p = base;
  GaitLoad out;
  out.errors = read_toml(text, source, gait_schema(p));
  if (out.errors.empty())
    for (const std::string& e : p.validate())
      out.errors.push_back(source + ": " + e);
  if (out.errors.empty()) out.params = p;
  return out;
}

GaitLoad load_gait_params(const std::string& path, const gait::GaitParams& base) {
  GaitLoad out;
  if (const auto text = read_text_file(path, out.errors))
    return parse_gait_params(*text, path, base);
  return out;
}

std::vector<std::string> gait_param_keys() {
  gait::GaitParams p;
  return gait_schema(p).keys();
}

std::string gait_params_toml(const gait::GaitParams& p, const std::string& header) {
  std::ostringstream f;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    f << (line.empty() ? "#" : "# " + line) << "\n";
  f << "\ncycle_ticks = " << p.cycle_ticks << "  # one gait cycle = one step, 8 ms ticks\n"
    << "pattern = \"" << (p.pattern == gait::GaitPattern::kTrot ? "trot" : "walk") << "\"\n"
    << "duty = " << shortest(p.duty) << "  # share of the cycle a paw is on the ground\n"
    << "\n[stance]\n"
    << "height_m = " << shortest(p.stance_height_m) << "  # ground below the body centre\n"
    << "body_tilt_rad = " << shortest(p.body_tilt_rad) << "  # nose down positive\n"
    << "front_dx_m = " << shortest(p.home_dx_front_m)
    << "  # paw neutral point ahead of the shoulder\n"
    << "hind_dx_m = " << shortest(p.home_dx_hind_m) << "\n"
    << "dy_m = " << shortest(p.home_dy_m) << "  # outward of the shoulder\n"
    << "step_height_m = " << shortest(p.step_height_m) << "  # paw lift in swing\n"
    << "\n[commands]  # the body velocity each one-step command stands for\n"
    << "forward_m_s = " << shortest(p.forward_m_s) << "  # MF\n"
    << "backward_m_s = " << shortest(p.backward_m_s) << "  # BACKWARD\n"
    << "sideways_m_s = " << shortest(p.sideways_m_s) << "  # SIDE_LEFT, SIDE_RIGHT\n"
    << "turn_rad_s = " << shortest(p.turn_rad_s) << "  # LT, RT on the spot\n"
    << "arc_forward_m_s = " << shortest(p.arc_forward_m_s) << "  # LF, RF\n"
    << "arc_turn_rad_s = " << shortest(p.arc_turn_rad_s) << "\n"
    << "forward_trim_rad_s = " << shortest(p.forward_trim_rad_s)
    << "  # MF's yaw rate: cancels the trot's heading drift\n"
    << "sprint_m_s = " << shortest(p.sprint_m_s) << "  # SPRINT (0: MF's speed)\n"
    << "\n[limits]  # of any velocity, then of the longest paw stroke over one stance\n"
    << "max_vx_m_s = " << shortest(p.max_vx_m_s) << "\n"
    << "max_vy_m_s = " << shortest(p.max_vy_m_s) << "\n"
    << "max_yaw_rad_s = " << shortest(p.max_yaw_rad_s) << "\n"
    << "max_stroke_m = " << shortest(p.max_stroke_m) << "\n"
    << "\n[blending]  # the executed velocity's largest change per cycle\n"
    << "max_dv_m_s = " << shortest(p.max_dv_m_s) << "\n"
    << "max_dyaw_rad_s = " << shortest(p.max_dyaw_rad_s) << "\n"
    << "\n[kick]  # the paw kick (KICK_LEFT, KICK_RIGHT): phases in ticks, points in m\n"
    << "shift_ticks = " << p.kick.shift_ticks << "\n"
    << "lift_ticks = " << p.kick.lift_ticks << "\n"
    << "strike_ticks = " << p.kick.strike_ticks << "\n"
    << "hold_ticks = " << p.kick.hold_ticks << "\n"
    << "lower_ticks = " << p.kick.lower_ticks << "\n"
    << "unshift_ticks = " << p.kick.unshift_ticks << "\n"
    << "shift_x_m = " << shortest(p.kick.shift_x_m) << "\n"
    << "shift_y_m = " << shortest(p.kick.shift_y_m) << "  # toward the kicking side\n"
    << "windup_x_m = " << shortest(p.kick.windup_x_m) << "  # from the body centre\n"
    << "lift_z_m = " << shortest(p.kick.lift_z_m) << "  # above the ground\n"
    << "strike_x_m = " << shortest(p.kick.strike_x_m) << "\n"
    << "strike_z_m = " << shortest(p.kick.strike_z_m) << "  # above the ground\n"
    << "paw_y_m = " << shortest(p.kick.paw_y_m) << "  # the kicking paw, out of the body's axis\n";
  return f.str();
}

}  // namespace quadfuzz::config
