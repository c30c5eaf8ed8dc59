// One simulated body for both runtimes: the distributed simulator node, fed the joint
// targets a lockstep run sent, publishes the same vision frames, joint states and ground
// truth as the lockstep run logged -- byte for byte.
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <filesystem>
#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/truth_t.hpp>
#include <quadfuzz/vision_t.hpp>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/runtime/lockstep.hpp"
#include "quadfuzz/runtime/sim_body.hpp"
#include "quadfuzz/runtime/sim_node.hpp"

namespace quadfuzz::runtime {
namespace {

using Bytes = std::vector<unsigned char>;

// Every message of `channel` in an LCM log, in order.
std::vector<Bytes> read_log(const std::string& path, const std::string& channel) {
  std::vector<Bytes> out;
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  EXPECT_NE(log, nullptr) << path;
  if (!log) return out;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log)) {
    if (channel == e->channel) {
      const auto* d = static_cast<const unsigned char*>(e->data);
      out.emplace_back(d, d + e->datalen);
    }
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  return out;
}

struct Collect {
  std::vector<Bytes>* out;
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    const auto* d = static_cast<const unsigned char*>(rbuf->data);
    static_cast<Collect*>(self)->out->emplace_back(d, d + rbuf->data_size);
  }
};

TEST(SimBody, TheDistributedNodeSeesWhatTheLockstepRunSaw) {
  auto s = scenario::load_scenario(QF_SOURCE_DIR "/config/attacker.toml", "");
  ASSERT_TRUE(s.scenario) << s.errors.at(0);
  scenario::Scenario sc = *s.scenario;
  sc.seconds = 3;  // past the stand, into the search and the first steps
  auto robot = sim::load_robot(sc.model_path);
  ASSERT_TRUE(robot.robot);
  auto fll = fuzzy::read_fll_file(sc.task.flc_path);
  ASSERT_TRUE(fll.spec);
  auto flc = behaviors::ApproachBall::build(*fll.spec, nullptr);
  ASSERT_TRUE(flc);
  const RobotConfig cfg = scenario::controller_config(sc);

  const std::string log = (std::filesystem::temp_directory_path() /
                           ("qf_sim_body_" + std::to_string(::getpid()) + ".lcm"))
                              .string();
  RunOptions o;
  o.log_path = log;
  o.stop_at_end = false;
  const RunResult lockstep = run_lockstep(sc, *robot.robot, cfg, *flc, o);
  const auto vision = read_log(log, channels::kVision);
  const auto joints = read_log(log, channels::kJointState);
  const auto truth = read_log(log, channels::kTruth);
  const auto targets = read_log(log, channels::kJointTargets);
  std::filesystem::remove(log);
  ASSERT_GT(vision.size(), 50u);
  ASSERT_EQ(targets.size(), joints.size());  // one of each per tick

  // The node on an in-process bus; the lockstep run's targets go onto it before each tick.
  lcm_t* bus = lcm_create("memq://");
  ASSERT_NE(bus, nullptr);
  std::vector<Bytes> node_vision, node_joints, node_truth;
  Collect cv{&node_vision}, cj{&node_joints}, ct{&node_truth};
  lcm_subscribe(bus, channels::kVision, &Collect::on, &cv);
  lcm_subscribe(bus, channels::kJointState, &Collect::on, &cj);
  lcm_subscribe(bus, channels::kTruth, &Collect::on, &ct);
  {
    LogPublisher log("", nullptr);
    SimNodeDriver driver(bus, log, sc);
    SimBody body(sc, *robot.robot, RobotController(cfg, *flc).motion().walk().stance_pose(),
                 cfg.motion.gait.tick_s);
    size_t tick = 0;
    bool running = true;
    while (running) {
      if (tick < targets.size())
        lcm_publish(bus, channels::kJointTargets, targets[tick].data(),
                    static_cast<unsigned>(targets[tick].size()));
      running = body.tick(driver);
      ++tick;
    }
    driver.drain();
    EXPECT_EQ(driver.counters().targets_received, static_cast<int64_t>(targets.size()));
    EXPECT_EQ(driver.counters().targets_rejected, 0);
    const RunResult node = body.finish(std::chrono::steady_clock::now());
    EXPECT_EQ(node.vision_frames, lockstep.vision_frames);
    EXPECT_EQ(node.end.body.translation(), lockstep.end.body.translation());
  }
  lcm_destroy(bus);
  ASSERT_EQ(node_vision.size(), vision.size());
  for (size_t i = 0; i < vision.size(); ++i)
    ASSERT_EQ(node_vision[i], vision[i]) << "vision frame " << i;
  EXPECT_EQ(node_joints, joints);
  EXPECT_EQ(node_truth, truth);
}

}  // namespace
}  // namespace quadfuzz::runtime
