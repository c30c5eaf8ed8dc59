// The distributed mode: `quadfuzz sim --lcm-url` (the body) and `quadfuzz motion` (the
// controller's motion node) as two processes on UDP multicast with TTL 0. This test plays the
// behaviour layer: it sends MF step commands; the robot must walk forward in the simulator.
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <vector>

#include "../support/lcm_publish.hpp"
#include "../support/spawn.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7694?ttl=0";

struct Seen {
  int vision = 0, state = 0, truth = 0;
  static void on(const lcm_recv_buf_t*, const char* channel, void* self) {
    auto* s = static_cast<Seen*>(self);
    const std::string c = channel;
    if (c == channels::kVision) ++s->vision;
    if (c == channels::kJointState) ++s->state;
    if (c == channels::kTruth) ++s->truth;
  }
};

TEST(Distributed, SimAndMotionNodeWalkTheRobotOverUdpm) {
  lcm_t* bus = lcm_create(kUrl);
  if (bus == nullptr) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  Seen seen;
  lcm_subscribe(bus, channels::kVision, &Seen::on, &seen);
  lcm_subscribe(bus, channels::kJointState, &Seen::on, &seen);
  lcm_subscribe(bus, channels::kTruth, &Seen::on, &seen);
  test::Child motion =
      test::spawn({QF_QUADFUZZ_BIN, "motion", "--lcm-url", kUrl, "--seconds", "7"});
  test::Child sim =
      test::spawn({QF_QUADFUZZ_BIN, "sim", "--lcm-url", kUrl, "--seconds", "6", "--json"});
  ASSERT_GT(motion.pid, 0);
  ASSERT_GT(sim.pid, 0);
  // Wait for the simulator to publish, stand 1 s, then MF for 4 s (~30 Hz).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (seen.state == 0 && std::chrono::steady_clock::now() < deadline)
    lcm_handle_timeout(bus, 10);
  ASSERT_GT(seen.state, 0) << "the simulator never published";
  const auto start = std::chrono::steady_clock::now();
  int32_t seq = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(5000)) {
    lcm_handle_timeout(bus, 30);
    if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(1000)) continue;
    step_command_t c{};
    c.utime = seq * 33000;
    c.seq = seq++;
    c.command = step_command_t::MF;
    ASSERT_EQ(test::publish(bus, channels::kStepCommand, c), 0);
  }
  int sim_exit = 0, motion_exit = 0;
  const std::string sim_out = test::finish(sim, &sim_exit);
  const std::string motion_out = test::finish(motion, &motion_exit);
  lcm_destroy(bus);
  ASSERT_EQ(sim_exit, 0) << sim_out;
  ASSERT_EQ(motion_exit, 0) << motion_out;
  const auto j = nlohmann::json::parse(sim_out);
  std::printf("distributed: forward %.0f mm/s, %d targets, %d vision frames seen\n",
              j["forward_speed_mm_s"].get<double>(), j["targets_received"].get<int>(), seen.vision);
  EXPECT_EQ(j["mode"], "distributed");
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_GT(j["targets_received"].get<int>(), 400);  // ~125 per second
  EXPECT_EQ(j["targets_rejected"].get<int>(), 0);
  // 4 s of MF within 6 s of simulation, the start blended: well over 50 mm/s on average.
  EXPECT_GT(j["forward_speed_mm_s"].get<double>(), 50.0);
  EXPECT_GT(seen.vision, 60);  // 30 frames/s
  EXPECT_GT(seen.truth, 0);
}

}  // namespace
}  // namespace quadfuzz
