// The robot controller on LCM (quadfuzz-robot), with the real-time rules kept: the control
// loop never touches LCM. An I/O thread owns the bus: it receives vision_t and the trunk's
// accelerometer from joint_state_t (checked decoding; bad messages counted and dropped) into
// triple buffers the loop reads, and
// publishes what the loop leaves in three others: joint_targets_t and step_command_t every
// tick, behavior_t once per decision.
#pragma once

#include <lcm/lcm.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <quadfuzz/behavior_t.hpp>
#include <string>
#include <thread>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/runtime/lcm_motion_transport.hpp"
#include "quadfuzz/runtime/triple_buffer.hpp"

namespace quadfuzz::runtime {

class LcmRobotTransport {
 public:
  explicit LcmRobotTransport(const std::string& url);
  ~LcmRobotTransport();
  LcmRobotTransport(const LcmRobotTransport&) = delete;
  LcmRobotTransport& operator=(const LcmRobotTransport&) = delete;

  bool good() const noexcept { return lcm_ != nullptr; }
  void start();
  void stop();

  // Loop side: wait-free.
  bool poll_vision(behaviors::VisionFrame& out) noexcept { return vision_.read(out); }
  bool poll_accel(std::array<double, 3>& out) noexcept { return accel_.read(out); }
  void post_targets(const TargetsOut& t) noexcept { targets_.write(t); }
  void post_command(const StepCommandIn& c) noexcept { commands_.write(c); }
  void post_behavior(const behavior_t& b) noexcept { behavior_.write(b); }

  uint32_t bad_messages() const noexcept { return bad_.load(std::memory_order_relaxed); }
  uint32_t frames_received() const noexcept { return frames_.load(std::memory_order_relaxed); }
  uint32_t published() const noexcept { return published_.load(std::memory_order_relaxed); }

 private:
  static void on_vision(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void on_joint_state(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  void io_loop();
  template <class Msg>
  void publish(const char* channel, const Msg& m);

  lcm_t* lcm_ = nullptr;
  lcm_subscription_t* sub_ = nullptr;
  lcm_subscription_t* joint_state_sub_ = nullptr;
  TripleBuffer<behaviors::VisionFrame> vision_;
  TripleBuffer<std::array<double, 3>> accel_;
  int64_t last_joint_state_utime_ = -1;  // the I/O thread's only
  TripleBuffer<TargetsOut> targets_;
  TripleBuffer<StepCommandIn> commands_;
  TripleBuffer<behavior_t> behavior_;
  std::atomic<bool> running_{false};
  std::atomic<uint32_t> bad_{0}, frames_{0}, published_{0};
  std::thread io_;
  std::vector<unsigned char> buf_;
};

}  // namespace quadfuzz::runtime
