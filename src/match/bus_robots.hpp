// The distributed mode's robots (src/match only): each robot's controller a program on an
// LCM bus (quadfuzz-robot --match), reached on its own channels (lcmtypes/channels.hpp):
// its camera's vision_t and its joint_state_t out, its joint_targets_t (decoded, validated,
// in sequence), behavior_t and team_t in; the game controller's state out; the wireless's
// deliveries out on each receiver's QF_TEAM_IN channel. Every message waiting is handled at
// the start of each tick, without blocking.
#pragma once

#include <lcm/lcm.h>

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "match_robots.hpp"
#include "quadfuzz/match/match.hpp"
#include "quadfuzz/runtime/lcm_robot_transport.hpp"
#include "quadfuzz/runtime/sequence_gate.hpp"

namespace quadfuzz::match::detail {

class BusRobots final : public MatchRobots {
 public:
  /// `who`: each robot's team and number, in the world's order.
  BusRobots(lcm_t* bus, const std::vector<std::pair<int, int>>& who);
  ~BusRobots() override;
  BusRobots(const BusRobots&) = delete;
  BusRobots& operator=(const BusRobots&) = delete;

  void begin_tick(int64_t utime) override;
  void game_state(const game_state_t& m) override;
  void kickoff(int, const sim::RobotPose2D&, int64_t) override {}  // in game_state_t
  void vision(int i, const behaviors::VisionFrame& frame) override;
  bool tick(int i, const sim::JointState& js, bool stand, int64_t utime,
            gait::JointArray& targets) override;
  std::optional<behavior_t> decision(int i) override;
  void sent(int64_t utime, const std::function<void(int, const team_t&)>& take) override;
  void hear(int i, const team_t& m, int64_t utime) override;
  /// The bus's counters into each robot's figures (same order).
  void figures(std::vector<RobotFigures>& robots) const;

  /// The sequence gate's silence after which a robot's program is taken as restarted, us.
  static constexpr int64_t kTargetsTimeoutUs = 500'000;

 private:
  enum class Kind { kTargets, kBehavior, kTeam };
  struct Sub {
    BusRobots* self;
    int robot;
    Kind kind;
    lcm_subscription_t* sub = nullptr;
  };
  struct Robot {
    int team = 0, number = 0;
    runtime::RobotChannels ch;  // the robot program's own (lcmtypes/channels.hpp)
    runtime::SequenceGate gate{kTargetsTimeoutUs};
    bool fresh = false;
    gait::JointArray latest{};
    std::deque<behavior_t> decided;
    std::vector<team_t> sent;
    int64_t targets_received = 0, targets_rejected = 0;
    int32_t behaviors_rejected = 0, team_rejected = 0;
  };
  static void on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* sub);
  void receive(const Sub& s, const void* data, int size);
  template <class Msg>
  void publish(const std::string& channel, const Msg& m);

  lcm_t* bus_;
  std::vector<Robot> rs_;
  std::deque<Sub> subs_;  // stable addresses for the handlers
  int64_t now_us_ = 0;
  std::vector<unsigned char> buf_;
};

}  // namespace quadfuzz::match::detail
