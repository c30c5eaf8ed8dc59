// Where the paw kick sends a ball, by where the ball lies: for each ball position in front
// of the standing robot (body frame, m), the robot stands 0.4 s, then the gait's KICK_LEFT
// (or KICK_RIGHT for a ball on the right) runs; after 5 s the ball's travel ahead and across,
// its direction, its top speed and whether the robot fell. The gait::KickParams and the
// behaviour's box ([kick] paw_x_*, paw_y_* of config/robot.toml) come from this table
// (docs/behaviours.md §5). Deterministic: ODE's exact solver, no noise.
//
//   paw_kick_reach [--gait FILE] [--x X1,X2,...] [--y Y1,Y2,...]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/sim/world.hpp"

using namespace quadfuzz;

int main(int argc, char** argv) {
  CLI::App app{"paw_kick_reach: where the paw kick sends a ball, by where the ball lies"};
  std::string urdf = QF_SOURCE_DIR "/models/quadfuzz_ers7.urdf", gait_file;
  std::vector<double> xs = {0.14, 0.15, 0.16, 0.17, 0.18},
                      ys = {0.015, 0.025, 0.035, 0.045, 0.055, 0.065};
  app.add_option("--urdf", urdf)->check(CLI::ExistingFile);
  app.add_option("--gait", gait_file, "gait file (TOML, its [kick])")->check(CLI::ExistingFile);
  app.add_option("--x", xs, "the ball's centre ahead of the body centre, m")->delimiter(',');
  app.add_option("--y", ys, "... and beside the axis, m (negative: the right paw)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  gait::GaitParams gp;
  if (!gait_file.empty()) {
    const auto g = config::load_gait_params(gait_file);
    if (!g.params) {
      for (const auto& e : g.errors)
        std::fprintf(stderr, "paw_kick_reach: %s\n", e.c_str());
      return 2;
    }
    gp = *g.params;
  }
  const auto robot = sim::load_robot(urdf);
  if (!robot.robot) {
    for (const auto& e : robot.errors)
      std::fprintf(stderr, "paw_kick_reach: %s\n", e.c_str());
    return 2;
  }
  const gait::RobotModel model;
  if (const std::string why = gait::WalkEngine(model, gp).kick_problem(); !why.empty()) {
    std::fprintf(stderr, "paw_kick_reach: %s\n", why.c_str());
    return 2;
  }
  std::printf("ball_x_m,ball_y_m,ahead_m,across_m,direction_deg,top_speed_m_s,fell\n");
  for (const double bx : xs)
    for (const double by : ys) {
      gait::WalkEngine engine(model, gp);
      sim::WorldSpec spec;
      sim::World w(*robot.robot, spec);
      w.reset({0, 0, 0}, engine.stance_pose(), {bx, by, spec.ball.radius_m});
      const int per_tick = sim::physics_steps_per_tick(spec.physics.step_s, gp.tick_s);
      const auto kick = by >= 0 ? gait::StepCommand::kKickLeft : gait::StepCommand::kKickRight;
      double top = 0;
      bool fell = false;
      for (int tick = 0; tick < static_cast<int>(std::lround(5.4 / gp.tick_s)); ++tick) {
        gait::WalkInput in;
        in.command = tick * gp.tick_s < 0.4 ? gait::StepCommand::kStop : kick;
        in.head_rad = {-0.5, 0, 0.3};
        w.set_targets(engine.step(in).joints);
        for (int i = 0; i < per_tick; ++i) {
          w.step();
          const sim::Truth t = w.truth();
          top = std::max(top, t.ball_velocity.head<2>().norm());
          fell = fell || t.fell;
        }
      }
      const sim::Truth t = w.truth();
      const double ahead = t.ball.x() - bx, across = t.ball.y() - by;
      std::printf("%.3f,%.3f,%.3f,%.3f,%.1f,%.2f,%d\n", bx, by, ahead, across,
                  std::atan2(across, ahead) * 180 / M_PI, top, fell ? 1 : 0);
    }
  return 0;
}
