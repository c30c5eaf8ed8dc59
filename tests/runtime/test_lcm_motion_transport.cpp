// The motion node on LCM: commands in through the I/O thread, targets out, bad messages
// counted, over the in-process bus.
#include <gtest/gtest.h>

#include <chrono>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <thread>
#include <vector>

#include "../support/lcm_publish.hpp"
#include "quadfuzz/runtime/lcm_motion_transport.hpp"

namespace quadfuzz::runtime {
namespace {

struct TargetsSeen {
  int count = 0;
  joint_targets_t last{};
  static void on(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    auto* s = static_cast<TargetsSeen*>(self);
    if (msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), s->last)) ++s->count;
  }
};

TEST(LcmMotionTransport, CommandsInTargetsOutBadMessagesCounted) {
  lcm_t* bus = lcm_create(channels::kInProcessLcmUrl);
  ASSERT_NE(bus, nullptr);
  TargetsSeen seen;
  lcm_subscribe(bus, channels::kJointTargets, &TargetsSeen::on, &seen);
  {
    LcmMotionTransport transport(bus);
    ASSERT_TRUE(transport.good());
    transport.start();
    step_command_t cmd{};
    cmd.utime = 1000;
    cmd.seq = 7;
    cmd.command = step_command_t::LT;
    ASSERT_EQ(test::publish(bus, channels::kStepCommand, cmd), 0);
    // wrong type: counted, dropped
    ASSERT_EQ(test::publish(bus, channels::kStepCommand, joint_state_t{}), 0);
    StepCommandIn got;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    bool have = false;
    while (!have && std::chrono::steady_clock::now() < deadline) {
      have = transport.poll_command(got);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(have);
    EXPECT_EQ(got.seq, 7);
    EXPECT_EQ(static_cast<int8_t>(got.command), step_command_t::LT);
    while (transport.bad_messages() == 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(transport.bad_messages(), 1u);

    TargetsOut t;
    t.utime = 5000;
    t.seq = 3;
    t.position_rad[13] = 0.25;
    transport.post_targets(t);
    while (transport.published() == 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(transport.published(), 1u);
    transport.stop();
  }
  // The published targets reach a subscriber on the same bus.
  for (int k = 0; k < 10 && seen.count == 0; ++k)
    lcm_handle_timeout(bus, 10);
  EXPECT_EQ(seen.count, 1);
  EXPECT_EQ(seen.last.seq, 3);
  EXPECT_EQ(seen.last.position_rad[13], 0.25);
  lcm_destroy(bus);
}

}  // namespace
}  // namespace quadfuzz::runtime
