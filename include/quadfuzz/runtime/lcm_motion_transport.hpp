// The motion node on LCM, with the real-time rules kept: the control loop never touches
// LCM. An I/O thread owns the bus: it receives step_command_t (checked decoding; bad
// messages are counted and dropped) into a triple buffer the loop reads, and publishes the
// joint_targets_t the loop leaves in another triple buffer.
#pragma once

#include <lcm/lcm.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/runtime/triple_buffer.hpp"

namespace quadfuzz::runtime {

/// One tick's targets as the loop hands them to the I/O thread.
struct TargetsOut {
  int64_t utime = 0;
  int32_t seq = 0;
  gait::JointArray position_rad{};
  int32_t clipped = 0;
};

class LcmMotionTransport {
 public:
  /// Opens its own bus at url; good() says whether that worked.
  explicit LcmMotionTransport(const std::string& url);
  /// Uses an existing bus (not owned), e.g. a memq:// bus shared with a test.
  explicit LcmMotionTransport(lcm_t* bus);
  ~LcmMotionTransport();
  LcmMotionTransport(const LcmMotionTransport&) = delete;
  LcmMotionTransport& operator=(const LcmMotionTransport&) = delete;

  bool good() const noexcept { return lcm_ != nullptr; }
  void start();  // starts the I/O thread
  void stop();   // joins it

  // Loop side: wait-free.
  bool poll_command(StepCommandIn& out) noexcept { return commands_.read(out); }
  void post_targets(const TargetsOut& t) noexcept { targets_.write(t); }

  uint32_t bad_messages() const noexcept { return bad_messages_.load(std::memory_order_relaxed); }
  /// Commands replaced by a newer one before the loop read them (the loop sees their
  /// sequence numbers as a gap; the rest of its "lost" count is loss on the wire).
  uint32_t superseded() const noexcept { return superseded_.load(std::memory_order_relaxed); }
  /// Valid step commands received from the bus.
  uint32_t received() const noexcept { return received_.load(std::memory_order_relaxed); }
  uint32_t published() const noexcept { return published_.load(std::memory_order_relaxed); }

 private:
  static void on_command(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  void io_loop();

  lcm_t* lcm_ = nullptr;
  bool owns_ = false;
  lcm_subscription_t* sub_ = nullptr;
  TripleBuffer<StepCommandIn> commands_;
  TripleBuffer<TargetsOut> targets_;
  std::atomic<bool> running_{false};
  std::atomic<uint32_t> bad_messages_{0}, published_{0}, superseded_{0}, received_{0};
  std::thread io_;
};

}  // namespace quadfuzz::runtime
