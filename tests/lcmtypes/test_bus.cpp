// Publisher and subscriber exchange every message type over LCM: the in-process provider
// (memq://) and UDP multicast with TTL 0 (udpm://, loopback only).
#include <gtest/gtest.h>

#include <lcm/lcm.h>
#include <chrono>

#include <memory>

#include "../support/lcm_publish.hpp"
#include "sample_messages.hpp"

namespace quadfuzz {
namespace {

// LCM's C API: Debian's LCM 1.3.1 C++ subscribe() hands its callback a null handler when
// built with -fsanitize=undefined (seen in the asan preset), so the project uses the C API.
using Bus = std::unique_ptr<lcm_t, decltype(&lcm_destroy)>;
Bus open_bus(const char* url) {
  return Bus(lcm_create(url), &lcm_destroy);
}

// Receives raw buffers and decodes them with the project's checked decoder.
template <class Msg>
struct Receiver {
  int received = 0;
  int rejected = 0;
  Msg last{};
  static void on_message(const lcm_recv_buf_t* rbuf, const char* /*channel*/, void* self) {
    auto* rx = static_cast<Receiver*>(self);
    Msg m{};
    if (msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
      rx->last = m;
      ++rx->received;
    } else {
      ++rx->rejected;
    }
  }
};

template <class Msg>
void exchange(lcm_t* bus, const char* channel, const Msg& sent) {
  Receiver<Msg> rx;
  lcm_subscription_t* sub = lcm_subscribe(bus, channel, &Receiver<Msg>::on_message, &rx);
  ASSERT_NE(sub, nullptr);
  // udpm delivery is asynchronous and may drop a datagram; resend until received or timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (rx.received == 0 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_EQ(test::publish(bus, channel, sent), 0);
    lcm_handle_timeout(bus, 100);
  }
  lcm_unsubscribe(bus, sub);
  ASSERT_EQ(rx.received > 0, true) << "nothing received on " << channel;
  EXPECT_EQ(rx.rejected, 0);
  EXPECT_EQ(test::encode(rx.last), test::encode(sent)) << channel;
}

void exchange_all(lcm_t* bus) {
  exchange(bus, channels::kVision, test::sample_vision());
  exchange(bus, channels::kStepCommand, test::sample_step_command());
  exchange(bus, channels::kJointTargets, test::sample_joint_targets());
  exchange(bus, channels::kJointState, test::sample_joint_state());
  exchange(bus, channels::kTruth, test::sample_truth());
  exchange(bus, channels::kBehavior, test::sample_behavior());
  exchange(bus, channels::kLearning, test::sample_learning());
}

TEST(MemqBus, EveryTypeArrives) {
  Bus bus = open_bus(channels::kInProcessLcmUrl);
  ASSERT_NE(bus, nullptr);
  exchange_all(bus.get());
}

TEST(MemqBus, GarbageOnAChannelIsRejectedNotDelivered) {
  Bus bus = open_bus(channels::kInProcessLcmUrl);
  ASSERT_NE(bus, nullptr);
  Receiver<step_command_t> rx;
  lcm_subscribe(bus.get(), channels::kStepCommand, &Receiver<step_command_t>::on_message, &rx);
  // the wrong type on the channel
  ASSERT_EQ(test::publish(bus.get(), channels::kStepCommand, test::sample_vision()), 0);
  lcm_handle_timeout(bus.get(), 100);
  EXPECT_EQ(rx.received, 0);
  EXPECT_EQ(rx.rejected, 1);
}

TEST(UdpmBus, EveryTypeArrivesWithTtlZero) {
  // A port of the tests' own, so a running quadfuzz on the default port is not disturbed.
  Bus bus = open_bus("udpm://239.255.76.67:7699?ttl=0");
  if (bus == nullptr) {
    GTEST_SKIP() << "LCM could not open udpm:// (no multicast route?). Fix: "
                    "sudo ip route add 239.0.0.0/8 dev lo";
  }
  exchange_all(bus.get());
}

}  // namespace
}  // namespace quadfuzz
