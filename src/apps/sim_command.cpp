#include "sim_command.hpp"

#include <lcm/lcm.h>
#include <poll.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <vector>

#include "quadfuzz/runtime/actuation_delay.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/scenario.hpp"
#include "quadfuzz/sim/world.hpp"

#ifndef QF_SOURCE_DIR
#error "QF_SOURCE_DIR must name the source tree (for the default model)"
#endif

namespace quadfuzz::apps {
namespace {

// Publishes every message into an LCM log (LCM's file provider; lcm-logplayer replays it)
// and, in the distributed mode, onto the bus.
class Publisher {
 public:
  Publisher(const std::string& log_path, lcm_t* bus) : bus_(bus) {
    if (!log_path.empty()) log_ = lcm_create(("file://" + log_path + "?mode=w").c_str());
  }
  ~Publisher() {
    if (log_) lcm_destroy(log_);
  }
  bool log_failed(const std::string& path) const { return !path.empty() && !log_; }
  template <class Msg>
  void publish(const char* channel, const Msg& m) {
    if (!log_ && !bus_) return;
    buf_.resize(static_cast<size_t>(m.getEncodedSize()));
    const int n = m.encode(buf_.data(), 0, static_cast<int>(buf_.size()));
    if (n <= 0) return;
    if (log_) lcm_publish(log_, channel, buf_.data(), static_cast<unsigned>(n));
    if (bus_) lcm_publish(bus_, channel, buf_.data(), static_cast<unsigned>(n));
  }

 private:
  lcm_t* log_ = nullptr;
  lcm_t* bus_;
  std::vector<unsigned char> buf_;
};

// The distributed mode's input: the newest valid joint_targets_t from the bus.
struct TargetsIn {
  bool fresh = false;
  int received = 0, rejected = 0;
  std::array<double, 15> position_rad{};
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    auto* t = static_cast<TargetsIn*>(self);
    joint_targets_t m{};
    if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
      ++t->rejected;
      return;
    }
    ++t->received;
    for (size_t j = 0; j < 15; ++j)
      t->position_rad[j] = m.position_rad[j];
    t->fresh = true;
  }
};

int command_code(const std::string& name) {
  for (int c = 0; c < gait::kNumStepCommands; ++c)
    if (name == gait::to_string(static_cast<gait::StepCommand>(c))) return c;
  return -1;
}

}  // namespace

void add_sim_command(CLI::App& app) {
  struct Options {
    std::string model = QF_SOURCE_DIR "/models/quadfuzz_ers7.urdf";
    std::string field = "legged2005";
    std::string command;
    std::string log, scenario, lcm_url;
    double seconds = 10, x_mm = 0, y_mm = 0, heading_deg = 0, ball_x_mm = 1000, ball_y_mm = 0;
    uint64_t seed = 1;
    int delay_steps = 1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "sim",
      "Run the ODE-simulated robot headless, in lockstep with the controller (the simulator "
      "is the clock). Positions in mm and angles in degrees, field frame: origin at the centre "
      "spot, +x toward the opponent goal, +y left, heading counter-clockwise from +x.");
  auto* scenario_opt = cmd->add_option(
      "--scenario", o->scenario,
      "scenario file (TOML: pitch, physics, ball, camera noise, starts, seed, duration); "
      "--seconds and --seed given on the command line override it");
  cmd->add_option("--model", o->model, "robot URDF (without --scenario)")->check(CLI::ExistingFile);
  cmd->add_option("--field", o->field, "pitch preset")
      ->check(CLI::IsMember({"legged2004", "legged2005"}));
  cmd->add_option("--command", o->command,
                  "drive the robot with one fixed one-step command: MF LF RF LT RT BACKWARD "
                  "STOP SIDE_LEFT SIDE_RIGHT (the behaviours arrive with the attacker scenario)");
  auto* seconds_opt =
      cmd->add_option("--seconds", o->seconds, "simulated time, s")->check(CLI::PositiveNumber);
  cmd->add_option("--x-mm", o->x_mm, "robot start x, mm");
  cmd->add_option("--y-mm", o->y_mm, "robot start y, mm");
  cmd->add_option("--heading-deg", o->heading_deg, "robot start heading, deg");
  cmd->add_option("--ball-x-mm", o->ball_x_mm, "ball start x, mm");
  cmd->add_option("--ball-y-mm", o->ball_y_mm, "ball start y, mm");
  auto* seed_opt = cmd->add_option("--seed", o->seed, "seed of the physics and the camera noise");
  cmd->add_option("--log", o->log, "write an LCM log (lcm-logplayer replays it)");
  cmd->add_option("--delay-steps", o->delay_steps,
                  "actuation delay: a decision (one per gait cycle) executes this many steps "
                  "later")
      ->check(CLI::Range(0, runtime::ActuationDelay::kMaxSteps));
  cmd->add_flag("--json", o->json, "print a JSON summary");
  auto* url_opt = cmd->add_option(
      "--lcm-url", o->lcm_url,
      "distributed mode: run as a standalone node paced in real time, publishing vision_t, "
      "joint_state_t and truth_t and driving the servos with the joint_targets_t it receives "
      "(e.g. from `quadfuzz motion`); instead of --command");
  url_opt->excludes("--command");
  for (auto* start :
       {"--x-mm", "--y-mm", "--heading-deg", "--ball-x-mm", "--ball-y-mm", "--model", "--field"})
    cmd->get_option(start)->excludes(scenario_opt);
  cmd->callback([o, scenario_opt, seconds_opt, seed_opt, url_opt] {
    const bool distributed = url_opt->count() > 0;
    const int code = distributed ? 0 : command_code(o->command);
    if (!distributed && o->command.empty()) {
      std::cerr << "quadfuzz sim: --command NAME or --lcm-url URL is required\n";
      throw CLI::RuntimeError(2);
    }
    if (code < 0) {
      std::cerr << "quadfuzz sim: --command '" << o->command
                << "': expected one of MF LF RF LT RT BACKWARD STOP SIDE_LEFT SIDE_RIGHT\n";
      throw CLI::RuntimeError(2);
    }
    sim::Scenario sc;
    if (scenario_opt->count() > 0) {
      auto r = sim::load_scenario(o->scenario, o->model);
      if (!r.scenario) {
        for (const auto& e : r.errors)
          std::cerr << e << "\n";
        throw CLI::RuntimeError(2);
      }
      sc = *r.scenario;
    } else {
      sc.model_path = o->model;
      sc.world.field = *sim::FieldSpec::preset_named(o->field);
      sc.robot = {o->x_mm / 1000, o->y_mm / 1000, o->heading_deg * M_PI / 180};
      sc.ball = {o->ball_x_mm / 1000, o->ball_y_mm / 1000, 0};
      sc.seconds = o->seconds;
      sc.world.seed = o->seed;
    }
    if (seconds_opt->count() > 0) sc.seconds = o->seconds;
    if (seed_opt->count() > 0) sc.world.seed = o->seed;
    auto loaded = sim::load_robot(sc.model_path);
    if (!loaded.robot) {
      for (const auto& e : loaded.errors)
        std::cerr << e << "\n";
      throw CLI::RuntimeError(2);
    }
    const sim::WorldSpec& spec = sc.world;
    runtime::MotionConfig mcfg;
    if (const auto errors = mcfg.validate(); !errors.empty()) {
      for (const auto& e : errors)
        std::cerr << "quadfuzz sim: " << e << "\n";
      throw CLI::RuntimeError(2);
    }
    lcm_t* bus = nullptr;
    TargetsIn targets_in;
    if (distributed) {
      bus = lcm_create(o->lcm_url.c_str());
      if (!bus) {
        std::cerr << "quadfuzz sim: cannot open LCM at '" << o->lcm_url
                  << "' (no multicast route? sudo ip route add 239.0.0.0/8 dev lo)\n";
        throw CLI::RuntimeError(2);
      }
      lcm_subscribe(bus, channels::kJointTargets, &TargetsIn::on, &targets_in);
    }
    std::unique_ptr<lcm_t, decltype(&lcm_destroy)> bus_owner(bus, &lcm_destroy);
    Publisher log(o->log, bus);
    if (log.log_failed(o->log)) {
      std::cerr << "quadfuzz sim: --log " << o->log << ": cannot open for writing\n";
      throw CLI::RuntimeError(2);
    }
    auto world = std::make_unique<sim::World>(*loaded.robot, spec);
    auto node = std::make_unique<runtime::MotionNode>(mcfg);
    sim::Camera camera(sc.camera, spec.seed ^ 0x9e3779b97f4a7c15ull);
    world->reset(sc.robot, node->walk().stance_pose(), sc.ball);

    const double step = spec.physics.step_s;
    const int per_tick = static_cast<int>(std::lround(mcfg.gait.tick_s / step));
    const int64_t steps = static_cast<int64_t>(std::llround(sc.seconds / step));
    const sim::Truth start = world->truth();
    double heading = 0, last_raw = start.heading_rad;
    bool fell = false, scored = false;
    int64_t frame = 0;
    int32_t seq = 0;
    // Decisions once per gait cycle (one step), executed delay_steps later. The robot first
    // stands for two cycles, so that every run starts deciding from a settled stance.
    runtime::ActuationDelay delay(o->delay_steps);
    const int decision_ticks = mcfg.gait.cycle_ticks;
    auto executing = gait::StepCommand::kStop;
    int64_t tick = 0;
    double first_motion_s = -1;
    const auto t0 = std::chrono::steady_clock::now();
    auto physics_step = [&](int64_t k) {
      const int64_t now = world->utime();
      if (k % per_tick == 0) {
        // The servos' state each controller tick (before this tick's targets take effect).
        const sim::JointState js = world->joints();
        joint_state_t st{};
        st.utime = now;
        for (size_t j = 0; j < 15; ++j) {
          st.position_rad[j] = js.position_rad[j];
          st.velocity_rad_s[j] = js.velocity_rad_s[j];
        }
        log.publish(channels::kJointState, st);
      }
      if (!distributed && k % per_tick == 0) {
        if (tick >= 2 * decision_ticks && tick % decision_ticks == 0)
          executing = delay.push(static_cast<gait::StepCommand>(code));
        ++tick;
        runtime::MotionInput in;
        in.utime = now;
        in.command = runtime::StepCommandIn{now, seq++, static_cast<int8_t>(executing)};
        const runtime::MotionOutput out = node->step(in);
        world->set_targets(out.walk.joints);
        joint_targets_t jt{};
        jt.utime = now;
        jt.seq = seq;
        for (size_t j = 0; j < 15; ++j)
          jt.position_rad[j] = out.walk.joints[j];
        jt.clipped = out.walk.clipped;
        log.publish(channels::kJointTargets, jt);
      }
      if (now >= camera.frame_utime(frame)) {
        const sim::VisionReading v = camera.observe(
            world->frame_pose("camera"), world->truth().ball, spec.ball.radius_m, spec.field, now);
        const sim::JointState js = world->joints();
        vision_t vm{};
        vm.utime = now;
        vm.frame = static_cast<int32_t>(frame);
        vm.ball_seen = v.ball_seen;
        vm.ball_px = v.ball_px;
        vm.ball_bearing_rad = v.ball_bearing_rad;
        vm.ball_elevation_rad = v.ball_elevation_rad;
        vm.head_tilt_rad = js.position_rad[12];
        vm.head_pan_rad = js.position_rad[13];
        vm.head_nod_rad = js.position_rad[14];
        vm.goal_seen = v.goal_seen;
        vm.goal_bearing_rad = v.goal_bearing_rad;
        vm.goal_width_px = v.goal_width_px;
        log.publish(channels::kVision, vm);
        ++frame;
      }
      world->step();
      const sim::Truth t = world->truth();
      double d = t.heading_rad - last_raw;
      d -= 2 * M_PI * std::round(d / (2 * M_PI));
      heading += d;
      last_raw = t.heading_rad;
      fell = fell || t.fell;
      scored = scored || t.scored;
      if (first_motion_s < 0 &&
          (t.body.translation() - start.body.translation()).head<2>().norm() > 0.002)
        first_motion_s = t.utime * 1e-6;
      if (k % 10 == 0) {
        truth_t tm{};
        tm.utime = t.utime;
        tm.robot_x_m = t.body.translation().x();
        tm.robot_y_m = t.body.translation().y();
        tm.robot_z_m = t.body.translation().z();
        tm.robot_heading_rad = t.heading_rad;
        tm.robot_roll_rad = t.roll_rad;
        tm.robot_pitch_rad = t.pitch_rad;
        tm.ball_x_m = t.ball.x();
        tm.ball_y_m = t.ball.y();
        tm.ball_vx_m_s = t.ball_velocity.x();
        tm.ball_vy_m_s = t.ball_velocity.y();
        tm.fell = t.fell;
        tm.scored = t.scored;
        log.publish(channels::kTruth, tm);
      }
      if (world->diverged()) {
        std::cerr << "quadfuzz sim: the simulation diverged at " << world->utime() * 1e-6 << " s\n";
        throw CLI::RuntimeError(3);
      }
    };
    if (!distributed) {
      for (int64_t k = 0; k < steps; ++k)
        physics_step(k);
    } else {
      // Paced by the wall clock: one controller tick of physics per tick period.
      runtime::FixedRateLoop loop(static_cast<int64_t>(std::llround(mcfg.gait.tick_s * 1e9)));
      std::atomic<bool> stop{false};
      const int fd = lcm_get_fileno(bus);
      int64_t k = 0;
      loop.run(
          [&](uint64_t) {
            pollfd p{fd, POLLIN, 0};
            while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN))
              lcm_handle(bus);
            if (targets_in.fresh) {
              world->set_targets(targets_in.position_rad);
              targets_in.fresh = false;
            }
            for (int i = 0; i < per_tick && k < steps; ++i)
              physics_step(k++);
            if (k >= steps) stop = true;
          },
          stop);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const sim::Truth end = world->truth();
    const double sim_s = world->utime() * 1e-6;
    const Eigen::Vector3d d = end.body.translation() - start.body.translation();
    // Forward speed: displacement along the start heading.
    const double fwd = d.x() * std::cos(start.heading_rad) + d.y() * std::sin(start.heading_rad);
    nlohmann::json j = {{"command", distributed ? "" : o->command},
                        {"sim_time_s", sim_s},
                        {"wall_time_s", wall},
                        {"real_time_factor", sim_s / wall},
                        {"fell", fell},
                        {"scored", scored},
                        {"forward_speed_mm_s", fwd / sim_s * 1000},
                        {"heading_drift_deg", heading * 180 / M_PI},
                        {"final_x_mm", end.body.translation().x() * 1000},
                        {"final_y_mm", end.body.translation().y() * 1000},
                        {"final_heading_deg", end.heading_rad * 180 / M_PI},
                        {"vision_frames", frame},
                        {"delay_steps", delay.steps()},
                        {"first_motion_s", first_motion_s},
                        {"physics_step_s", step},
                        {"seed", spec.seed},
                        {"scenario", sc.name},
                        {"mode", distributed ? "distributed" : "lockstep"},
                        {"targets_received", targets_in.received},
                        {"targets_rejected", targets_in.rejected}};
    if (o->json)
      std::cout << j.dump(2) << "\n";
    else
      std::cout << "quadfuzz sim: " << (distributed ? "distributed" : o->command) << " for "
                << sim_s << " s: forward " << j["forward_speed_mm_s"].get<double>()
                << " mm/s, heading drift " << j["heading_drift_deg"].get<double>() << " deg, "
                << (fell ? "fell" : "upright") << ", real-time factor "
                << j["real_time_factor"].get<double>() << "\n";
  });
}

}  // namespace quadfuzz::apps
