// The robot controller on LCM (quadfuzz-robot), with the real-time rules kept: the control
// loop never touches LCM. An I/O thread owns the bus: it receives vision_t and the trunk's
// accelerometer from joint_state_t (checked decoding; bad messages counted and dropped) into
// triple buffers the loop reads, and
// publishes what the loop leaves in three others: joint_targets_t and step_command_t every
// tick, behavior_t once per decision. In a match (RobotChannels::match) the channels carry
// the robot's team and number, and two more come in -- its team-mates' team_t (queued: every
// one counts) and the game controller's game_state_t -- and its own team_t goes out.
#pragma once

#include <lcm/lcm.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/game_state_t.hpp>
#include <quadfuzz/team_t.hpp>
#include <string>
#include <thread>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/behaviors/team.hpp"
#include "quadfuzz/runtime/lcm_motion_transport.hpp"
#include "quadfuzz/runtime/spsc_queue.hpp"
#include "quadfuzz/runtime/triple_buffer.hpp"

namespace quadfuzz::runtime {

/// The channels a robot program uses (lcmtypes/channels.hpp).
struct RobotChannels {
  std::string vision, joint_state, joint_targets, step_command, behavior;
  std::string team_out, team_in, game_state;  // a match's; empty otherwise
  /// The lone robot's: the base names, no team or game channels.
  static RobotChannels single();
  /// Player `number` of `team` (0 red, 1 blue) in a match.
  static RobotChannels match(int team, int number);
};

class LcmRobotTransport {
 public:
  explicit LcmRobotTransport(const std::string& url,
                             const RobotChannels& channels = RobotChannels::single());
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
  // A match's (nothing arrives, and what is posted is not sent, without its channels).
  bool poll_team(behaviors::TeamMessage& out) noexcept { return team_in_.pop(out); }
  bool poll_game_state(game_state_t& out) noexcept { return game_state_.read(out); }
  void post_team(const team_t& m) noexcept { team_out_.write(m); }

  uint32_t bad_messages() const noexcept { return bad_.load(std::memory_order_relaxed); }
  uint32_t frames_received() const noexcept { return frames_.load(std::memory_order_relaxed); }
  uint32_t published() const noexcept { return published_.load(std::memory_order_relaxed); }
  /// Team messages dropped because the loop had not taken the ones before (a full queue).
  uint32_t team_dropped() const noexcept { return team_dropped_.load(std::memory_order_relaxed); }
  const RobotChannels& channels() const noexcept { return ch_; }
  /// Team messages waiting at most (three team-mates at 5 Hz each for over a second).
  static constexpr uint32_t kTeamQueue = 32;

 private:
  static void on_vision(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void on_joint_state(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void on_team(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void on_game_state(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  /// Decodes and validates a received message; false (counted in bad_messages) if refused.
  template <class Msg>
  bool decode(const lcm_recv_buf_t* rbuf, Msg& m) noexcept;
  void io_loop();
  template <class Msg>
  void publish(const std::string& channel, const Msg& m);

  RobotChannels ch_;
  lcm_t* lcm_ = nullptr;
  lcm_subscription_t* sub_ = nullptr;
  lcm_subscription_t* joint_state_sub_ = nullptr;
  lcm_subscription_t* team_sub_ = nullptr;
  lcm_subscription_t* game_state_sub_ = nullptr;
  TripleBuffer<behaviors::VisionFrame> vision_;
  TripleBuffer<std::array<double, 3>> accel_;
  int64_t last_joint_state_utime_ = -1;  // the I/O thread's only
  TripleBuffer<TargetsOut> targets_;
  TripleBuffer<StepCommandIn> commands_;
  TripleBuffer<behavior_t> behavior_;
  SpscQueue<behaviors::TeamMessage, kTeamQueue> team_in_;
  TripleBuffer<game_state_t> game_state_;
  TripleBuffer<team_t> team_out_;
  std::atomic<bool> running_{false};
  std::atomic<uint32_t> bad_{0}, frames_{0}, published_{0}, team_dropped_{0};
  std::thread io_;
  std::vector<unsigned char> buf_;
};

}  // namespace quadfuzz::runtime
