// The match's robots as the simulator reaches them (src/match only): the one play loop
// (match.cpp) drives either the controllers in this process (lockstep) or their programs on
// an LCM bus (bus_robots.cpp, the distributed mode) through this.
#pragma once

#include <quadfuzz/behavior_t.hpp>
#include <quadfuzz/game_state_t.hpp>
#include <quadfuzz/team_t.hpp>

#include <cstdint>
#include <functional>
#include <optional>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/gait/types.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::match::detail {

class MatchRobots {
 public:
  virtual ~MatchRobots() = default;
  /// At the start of each controller tick, before anything else (the bus: what came in).
  virtual void begin_tick(int64_t utime) = 0;
  /// The game controller's state, when it changes and twice a second.
  virtual void game_state(const game_state_t& m) = 0;
  /// A kick-off: robot i stands on `place` (its team's frame).
  virtual void kickoff(int i, const sim::RobotPose2D& place, int64_t utime) = 0;
  /// An exposure of robot i's camera.
  virtual void vision(int i, const behaviors::VisionFrame& frame) = 0;
  /// Robot i's tick: its joint state in (`stand`: the referee holds it or play is not on);
  /// true and its joint targets when it has new ones.
  virtual bool tick(int i, const sim::JointState& js, bool stand, int64_t utime,
                    gait::JointArray& targets) = 0;
  /// Robot i's decisions since the last call (behavior_t), one per call, oldest first.
  virtual std::optional<behavior_t> decision(int i) = 0;
  /// The team messages the robots sent since the last call, in the robots' order.
  virtual void sent(int64_t utime, const std::function<void(int from, const team_t&)>& take) = 0;
  /// A team message the wireless delivers to robot i.
  virtual void hear(int i, const team_t& m, int64_t utime) = 0;
};

}  // namespace quadfuzz::match::detail
