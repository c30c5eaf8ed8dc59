// Publisher and subscriber exchange every message type over LCM: the in-process provider
// (memq://) and UDP multicast with TTL 0 (udpm://, loopback only).
#include <gtest/gtest.h>

#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "sample_messages.hpp"

namespace quadfuzz {
namespace {

// Receives raw buffers and decodes them with the project's checked decoder.
template <class Msg>
struct Receiver {
  int received = 0;
  int rejected = 0;
  Msg last{};
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& /*channel*/) {
    Msg m{};
    if (msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
      last = m;
      ++received;
    } else {
      ++rejected;
    }
  }
};

template <class Msg>
void exchange(lcm::LCM& bus, const char* channel, const Msg& sent) {
  Receiver<Msg> rx;
  lcm::Subscription* sub = bus.subscribe(channel, &Receiver<Msg>::on_message, &rx);
  ASSERT_NE(sub, nullptr);
  // udpm delivery is asynchronous and may drop a datagram; resend until received or timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (rx.received == 0 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_EQ(bus.publish(channel, &sent), 0);
    bus.handleTimeout(100);
  }
  bus.unsubscribe(sub);
  ASSERT_EQ(rx.received > 0, true) << "nothing received on " << channel;
  EXPECT_EQ(rx.rejected, 0);
  EXPECT_EQ(test::encode(rx.last), test::encode(sent)) << channel;
}

void exchange_all(lcm::LCM& bus) {
  exchange(bus, channels::kVision, test::sample_vision());
  exchange(bus, channels::kStepCommand, test::sample_step_command());
  exchange(bus, channels::kJointTargets, test::sample_joint_targets());
  exchange(bus, channels::kJointState, test::sample_joint_state());
  exchange(bus, channels::kTruth, test::sample_truth());
  exchange(bus, channels::kBehavior, test::sample_behavior());
  exchange(bus, channels::kLearning, test::sample_learning());
}

TEST(MemqBus, EveryTypeArrives) {
  lcm::LCM bus(channels::kInProcessLcmUrl);
  ASSERT_TRUE(bus.good());
  exchange_all(bus);
}

TEST(MemqBus, GarbageOnAChannelIsRejectedNotDelivered) {
  lcm::LCM bus(channels::kInProcessLcmUrl);
  ASSERT_TRUE(bus.good());
  Receiver<step_command_t> rx;
  bus.subscribe(channels::kStepCommand, &Receiver<step_command_t>::on_message, &rx);
  const auto vision = test::encode(test::sample_vision());  // the wrong type on the channel
  bus.publish(channels::kStepCommand, vision.data(), static_cast<unsigned>(vision.size()));
  bus.handleTimeout(100);
  EXPECT_EQ(rx.received, 0);
  EXPECT_EQ(rx.rejected, 1);
}

TEST(UdpmBus, EveryTypeArrivesWithTtlZero) {
  // A port of the tests' own, so a running quadfuzz on the default port is not disturbed.
  lcm::LCM bus("udpm://239.255.76.67:7699?ttl=0");
  if (!bus.good()) {
    GTEST_SKIP() << "LCM could not open udpm:// (no multicast route?). Fix: "
                    "sudo ip route add 239.0.0.0/8 dev lo";
  }
  exchange_all(bus);
}

}  // namespace
}  // namespace quadfuzz
