// The motion node as a process on UDP multicast (TTL 0): a test publisher sends MF for one
// second and then goes silent; the node's joint targets arrive and move, and its watchdog
// stops the robot (reported in its JSON summary).
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <string>
#include <thread>
#include <vector>

#include "../support/lcm_publish.hpp"
#include "../support/spawn.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7696?ttl=0";

struct Targets {
  int count = 0;
  double min_j1 = 1e9, max_j1 = -1e9;
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    auto* t = static_cast<Targets*>(self);
    joint_targets_t m{};
    if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) return;
    ++t->count;
    t->min_j1 = std::min(t->min_j1, m.position_rad[0]);
    t->max_j1 = std::max(t->max_j1, m.position_rad[0]);
  }
};

TEST(MotionNodeProcess, DrivesTheLegsOverUdpmAndStopsWhenCommandsStop) {
  lcm_t* bus = lcm_create(kUrl);
  if (bus == nullptr) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  Targets targets;
  lcm_subscribe(bus, channels::kJointTargets, &Targets::on, &targets);

  test::Child child = test::spawn({QF_QUADFUZZ_BIN, "motion", "--lcm-url", kUrl, "--seconds", "4"});
  ASSERT_GT(child.pid, 0);

  // Wait until the node is up (its targets arrive), so no command is sent before it listens.
  const auto up_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (targets.count == 0 && std::chrono::steady_clock::now() < up_deadline)
    lcm_handle_timeout(bus, 10);
  ASSERT_GT(targets.count, 0) << "the motion node never published";
  targets = Targets{};
  // MF for 1 s (one per handled message or 33 ms), then silence (the watchdog: 0.5 s).
  const auto start = std::chrono::steady_clock::now();
  int32_t seq = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(1000)) {
    step_command_t c{};
    c.utime = seq * 33000;
    c.seq = seq++;
    c.command = step_command_t::MF;
    ASSERT_EQ(test::publish(bus, channels::kStepCommand, c), 0);
    lcm_handle_timeout(bus, 33);
  }
  const int during_walk = targets.count;
  const double swing = targets.max_j1 - targets.min_j1;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(2000))
    lcm_handle_timeout(bus, 50);

  int exit_code = 0;
  const std::string output = test::finish(child, &exit_code);
  lcm_destroy(bus);
  ASSERT_EQ(exit_code, 0) << output;

  EXPECT_GT(during_walk, 60);  // ~125 per second
  EXPECT_GT(swing, 0.05);      // the left-front rotator swung while walking (rad)
  const auto j = nlohmann::json::parse(output);
  EXPECT_GE(j["commands"].get<int>(), 20);
  // Nothing lost on the (loopback) wire, and every received command either reached the
  // node or was superseded in its mailbox by a newer one before the loop read it.
  EXPECT_EQ(j["received_commands"].get<int>(), seq);
  EXPECT_EQ(j["commands"].get<int>() + j["superseded_commands"].get<int>(),
            j["received_commands"].get<int>());
  EXPECT_EQ(j["watchdog_trips"].get<int>(), 1);
  EXPECT_EQ(j["ticks"].get<int>(), 500);
}

}  // namespace
}  // namespace quadfuzz
