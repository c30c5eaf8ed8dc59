// The distributed mode with the whole controller: `quadfuzz sim --lcm-url --scenario
// config/attacker.toml` (the body) and `quadfuzz-robot` (behaviours + gait) as two processes
// on UDP multicast with TTL 0. In 12 s of the paper's start the robot must find the ball
// and walk at it, and every message must arrive intact.
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

#include "../support/spawn.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7698?ttl=0";  // a port of its own (ctest -j)

struct Behavior {
  int received = 0, approaching = 0;
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    auto* b = static_cast<Behavior*>(self);
    behavior_t m{};
    if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) return;
    ++b->received;
    if (m.state == behavior_t::APPROACH_BALL) ++b->approaching;
  }
};

TEST(Distributed, SimAndRobotPlayTheAttackerScenarioOverUdpm) {
  lcm_t* bus = lcm_create(kUrl);
  if (bus == nullptr) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  Behavior seen;
  lcm_subscribe(bus, channels::kBehavior, &Behavior::on, &seen);
  test::Child robot = test::spawn({QF_ROBOT_BIN, "--lcm-url", kUrl, "--seconds", "13"});
  test::Child sim =
      test::spawn({QF_QUADFUZZ_BIN, "sim", "--lcm-url", kUrl, "--scenario",
                   QF_SOURCE_DIR "/config/attacker.toml", "--seconds", "12", "--json"});
  ASSERT_GT(robot.pid, 0);
  ASSERT_GT(sim.pid, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(12);
  while (std::chrono::steady_clock::now() < until)
    lcm_handle_timeout(bus, 50);
  int sim_exit = 0, robot_exit = 0;
  const std::string sim_out = test::finish(sim, &sim_exit);
  const std::string robot_out = test::finish(robot, &robot_exit);
  lcm_destroy(bus);
  ASSERT_EQ(sim_exit, 0) << sim_out;
  ASSERT_EQ(robot_exit, 0) << robot_out;
  const auto s = nlohmann::json::parse(sim_out);
  const auto r = nlohmann::json::parse(robot_out);
  std::printf("distributed robot: %d decisions, final distance to the ball %.0f mm\n",
              r["decisions"].get<int>(), s["final_dist_mm"].get<double>());
  EXPECT_EQ(s["mode"], "distributed");
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_GT(s["targets_received"].get<int>(), 1000);  // ~125 per second
  EXPECT_EQ(s["targets_rejected"].get<int>(), 0);
  EXPECT_EQ(r["bad_messages"].get<int>(), 0);
  EXPECT_GT(r["frames_received"].get<int>(), 250);  // 30 frames/s
  EXPECT_GT(r["decisions"].get<int>(), 20);         // one per 0.384 s step
  EXPECT_GT(seen.received, 20);
  EXPECT_GT(seen.approaching, 5);
  // From (-1950, -1120) mm the ball at (1000, 300) mm is 3.27 m away: at least 0.8 m closer.
  EXPECT_LT(s["final_dist_mm"].get<double>(), 3270 - 800);
}

}  // namespace
}  // namespace quadfuzz
