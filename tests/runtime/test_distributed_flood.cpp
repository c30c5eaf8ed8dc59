// The distributed attacker under a flood of garbage on every channel: for 8 s this test
// publishes, beside the real traffic, 300 messages a second on each of the project's six
// channels -- random bytes, real messages cut short, and real messages with a field no
// receiver may take (a NaN angle, a command code of 97, a boolean of 5) -- 14,400 in all, on
// this host only (TTL 0 in a network namespace of its own). Every receiver must refuse them
// and count them (the simulator's joint targets and behaviours, the robot's vision), and
// the robot must go on walking at the ball as it does on a clean bus.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/step_command_t.hpp>
#include <quadfuzz/truth_t.hpp>
#include <quadfuzz/vision_t.hpp>
#include <random>

#include "../support/robot_pair.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7713?ttl=0";  // a port of its own (ctest -j)
constexpr double kRatePerChannel = 300, kFromS = 2, kForS = 8;

template <class Msg>
std::vector<unsigned char> encoded(const Msg& m) {
  std::vector<unsigned char> b;
  msg::encode(m, b);
  return b;
}

// A message of the channel's type that decodes, with one field no validation accepts.
std::vector<unsigned char> invalid_message(const std::string& channel, std::mt19937& rng) {
  const bool second = rng() % 2 == 0;
  if (channel == channels::kVision) {
    vision_t m{};
    m.ball_seen = second ? 5 : 1;
    m.ball_px = NAN;
    return encoded(m);
  }
  if (channel == channels::kJointTargets) {
    joint_targets_t m{};
    m.seq = static_cast<int32_t>(rng());  // a forged sequence number, behind a bad angle
    m.position_rad[rng() % 15] = second ? NAN : 1e9;
    return encoded(m);
  }
  if (channel == channels::kStepCommand) {
    step_command_t m{};
    m.command = 97;
    return encoded(m);
  }
  if (channel == channels::kBehavior) {
    behavior_t m{};
    m.state = second ? 9 : -1;
    return encoded(m);
  }
  if (channel == channels::kJointState) {
    joint_state_t m{};
    m.velocity_rad_s[rng() % 15] = INFINITY;
    return encoded(m);
  }
  truth_t m{};
  m.robot_x_m = NAN;
  return encoded(m);
}

struct Flood {
  std::mt19937 rng{2026};
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  long sent = 0;
  const std::vector<std::string> channels_ = {channels::kVision,      channels::kJointTargets,
                                              channels::kStepCommand, channels::kBehavior,
                                              channels::kJointState,  channels::kTruth};

  void operator()(lcm_t* bus) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double in = std::min(std::max(t - kFromS, 0.0), kForS);
    const long due = std::lround(in * kRatePerChannel) * static_cast<long>(channels_.size());
    for (; sent < due; ++sent) {
      const std::string& channel = channels_[static_cast<size_t>(sent) % channels_.size()];
      std::vector<unsigned char> b;
      switch (rng() % 3) {
        case 0:  // random bytes
          b.resize(1 + rng() % 400);
          for (auto& x : b)
            x = static_cast<unsigned char>(rng());
          break;
        case 1:  // a real message cut short
          b = invalid_message(channel, rng);
          b.resize(rng() % b.size());
          if (b.empty()) b.push_back(0);
          break;
        default:
          b = invalid_message(channel, rng);
      }
      lcm_publish(bus, channel.c_str(), b.data(), static_cast<unsigned>(b.size()));
    }
  }
};

TEST(DistributedFlood, GarbageOnEveryChannelIsRefusedAndCountedAndTheRobotPlaysOn) {
  Flood flood;
  const test::PairRun run =
      test::run_robot_pair(kUrl, {"--scenario", QF_SOURCE_DIR "/config/attacker.toml"}, 12, 12,
                           [&](lcm_t* bus) { flood(bus); });
  if (!run.ran) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  ASSERT_EQ(run.sim_exit, 0) << run.sim_out;
  ASSERT_EQ(run.robot_exit, 0) << run.robot_out;
  const auto& s = run.sim;
  const auto& r = run.robot;
  std::printf(
      "flood: %ld messages; refused: %d joint targets and %d behaviours by the "
      "simulator, %d vision and joint-state messages by the robot; %d decisions, final "
      "distance %.0f mm\n",
      flood.sent, s["targets_rejected"].get<int>(), s["bus"]["behaviors_rejected"].get<int>(),
      r["bad_messages"].get<int>(), r["decisions"].get<int>(), s["final_dist_mm"].get<double>());
  EXPECT_EQ(flood.sent, std::lround(kForS * kRatePerChannel) * 6);
  // A sixth of the flood per channel: each receiver refused (nearly) all of its share.
  const int share = static_cast<int>(flood.sent / 6);
  EXPECT_GT(s["targets_rejected"].get<int>(), share * 9 / 10);
  EXPECT_GT(s["bus"]["behaviors_rejected"].get<int>(), share * 9 / 10);
  EXPECT_GT(r["bad_messages"].get<int>(), 2 * share * 9 / 10);  // vision_t and joint_state_t
  // Nothing of it got through: no forged sequence number moved the targets' stream.
  EXPECT_EQ(s["bus"]["targets_restarts"].get<int>(), 0);
  EXPECT_EQ(s["bus"]["targets_reordered"].get<int>(), 0);
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_GT(r["decisions"].get<int>(), 20);
  EXPECT_GT(run.seen.approaching, 5);
  EXPECT_LT(s["final_dist_mm"].get<double>(), 3270 - 800);
}

}  // namespace
}  // namespace quadfuzz
