// The distributed attacker over a bad bus (config/attacker_bus_faults.toml): every LCM
// message between the simulator node and quadfuzz-robot lost, doubled, delayed 50 ms or
// reordered, 5 % each, and the simulator stalled for 1.5 s at 5 s. The receivers' checks
// must meet every fault -- late and repeated joint targets and vision frames ignored and
// counted, gaps counted -- and the robot must never fall because of them: it walks at the
// ball as it does on a clean bus (test_distributed_robot.cpp), holds its legs while the
// simulator is stalled and goes on after it.
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/robot_pair.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7712?ttl=0";  // a port of its own (ctest -j)

TEST(DistributedFaults, TheAttackerWalksThroughBusFaultsAndASimulatorStall) {
  const test::PairRun run = test::run_robot_pair(
      kUrl, {"--scenario", QF_SOURCE_DIR "/config/attacker_bus_faults.toml"}, 12, 13.5);
  if (!run.ran) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  ASSERT_EQ(run.sim_exit, 0) << run.sim_out;
  ASSERT_EQ(run.robot_exit, 0) << run.robot_out;
  const auto& s = run.sim;
  const auto& r = run.robot;
  const auto& bus = s["bus"];
  std::printf(
      "bus faults: out %s, in %s; targets lost %d, late or repeated %d; robot: %d "
      "stale frames, %d decisions, %d tilt trips, final distance %.0f mm\n",
      bus["faults_out"].dump().c_str(), bus["faults_in"].dump().c_str(),
      bus["targets_lost"].get<int>(), bus["targets_reordered"].get<int>(),
      r["stale_frames"].get<int>(), r["decisions"].get<int>(), r["tilt_trips"].get<int>(),
      s["final_dist_mm"].get<double>());
  EXPECT_FALSE(s["fell"].get<bool>());
  // Every fault happened, both ways (5 % of ~3400 messages out and ~1500 in).
  for (const char* way : {"faults_out", "faults_in"})
    for (const char* fault : {"dropped", "duplicated", "delayed", "reordered"})
      EXPECT_GT(bus[way][fault].get<int>(), 20) << way << "." << fault;
  EXPECT_GE(bus["paused_s"].get<double>(), 1.45);
  // The robot's body watchdog held the legs through the stall (and again once the
  // simulator had ended), so the body woke to the targets it stopped with: no jump of a
  // gait run on blind, nothing tipped (before the watchdog, 3 of 8 runs tripped the tilt
  // guard here and the robot lost the ball).
  EXPECT_GE(r["body_holds"].get<int>(), 2);
  EXPECT_EQ(r["tilt_trips"].get<int>(), 0);
  // ... and the receivers saw them: late and repeated targets ignored, gaps counted, late
  // vision frames ignored by the local map; nothing garbled, so no validation rejects.
  EXPECT_GT(bus["targets_reordered"].get<int>(), 20);
  EXPECT_GT(bus["targets_lost"].get<int>(), 20);
  EXPECT_GT(r["stale_frames"].get<int>(), 0);
  EXPECT_EQ(s["stale_frames"], r["stale_frames"]);  // the robot's count, heard in behavior_t
  EXPECT_EQ(s["targets_rejected"].get<int>(), 0);
  EXPECT_EQ(r["bad_messages"].get<int>(), 0);
  // The robot plays on: as on a clean bus, at least 0.8 m closer to the ball in 12 s.
  EXPECT_GT(r["decisions"].get<int>(), 20);
  EXPECT_GT(run.seen.approaching, 5);
  EXPECT_LT(s["final_dist_mm"].get<double>(), 3270 - 800) << run.sim_out << run.robot_out;
}

}  // namespace
}  // namespace quadfuzz
