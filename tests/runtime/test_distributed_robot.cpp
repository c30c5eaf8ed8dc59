// The distributed mode with the whole controller: `quadfuzz sim --lcm-url --scenario
// config/attacker.toml` (the body) and `quadfuzz-robot` (behaviours + gait) as two processes
// on UDP multicast with TTL 0. In 12 s of the paper's start the robot must find the ball
// and walk at it, and every message must arrive intact.
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/robot_pair.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7698?ttl=0";  // a port of its own (ctest -j)

TEST(Distributed, SimAndRobotPlayTheAttackerScenarioOverUdpm) {
  const test::PairRun run =
      test::run_robot_pair(kUrl, {"--scenario", QF_SOURCE_DIR "/config/attacker.toml"}, 12, 12);
  if (!run.ran) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  ASSERT_EQ(run.sim_exit, 0) << run.sim_out;
  ASSERT_EQ(run.robot_exit, 0) << run.robot_out;
  const auto& s = run.sim;
  const auto& r = run.robot;
  std::printf("distributed robot: %d decisions, final distance to the ball %.0f mm\n",
              r["decisions"].get<int>(), s["final_dist_mm"].get<double>());
  EXPECT_EQ(s["mode"], "distributed");
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_GT(s["targets_received"].get<int>(), 1000);  // ~125 per second
  EXPECT_EQ(s["targets_rejected"].get<int>(), 0);
  EXPECT_EQ(s["bus"]["targets_reordered"].get<int>(), 0);
  EXPECT_EQ(r["bad_messages"].get<int>(), 0);
  EXPECT_EQ(r["stale_frames"].get<int>(), 0);
  EXPECT_GT(r["frames_received"].get<int>(), 250);  // 30 frames/s
  EXPECT_GT(r["decisions"].get<int>(), 20);         // one per 0.384 s step
  EXPECT_GT(run.seen.received, 20);
  EXPECT_GT(run.seen.approaching, 5);
  // From (-1950, -1120) mm the ball at (1000, 300) mm is 3.27 m away: at least 0.8 m closer.
  EXPECT_LT(s["final_dist_mm"].get<double>(), 3270 - 800);
  // The simulator judges the robot's pose estimate from its behavior_t, as lockstep does
  // (the paper's start in lockstep: about 120 mm).
  EXPECT_GT(s["loc_samples"].get<int>(), 20);
  EXPECT_LT(s["loc_median_error_mm"].get<double>(), 400);
  std::printf("distributed robot: pose error median %.0f mm over %d decisions\n",
              s["loc_median_error_mm"].get<double>(), s["loc_samples"].get<int>());
}

}  // namespace
}  // namespace quadfuzz
