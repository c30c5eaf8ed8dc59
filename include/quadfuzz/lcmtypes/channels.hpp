// LCM channel names: the one place each is written (docs/architecture.md §5).
#pragma once

#include <string>

namespace quadfuzz::channels {

inline constexpr const char* kVision = "QF_VISION";               // vision_t, 30 Hz
inline constexpr const char* kStepCommand = "QF_STEP_COMMAND";    // step_command_t, per decision
inline constexpr const char* kJointTargets = "QF_JOINT_TARGETS";  // joint_targets_t, 125 Hz
inline constexpr const char* kJointState = "QF_JOINT_STATE";      // joint_state_t, 125 Hz
inline constexpr const char* kTruth = "QF_TRUTH";                 // truth_t, sim only
inline constexpr const char* kBehavior = "QF_BEHAVIOR";           // behavior_t, per decision
inline constexpr const char* kLearning = "QF_LEARNING";           // learning_t, per generation
// A match (docs/match.md): the game controller's state, one channel for every robot. A
// robot's own channels in a match carry its team and number: the base name, "_R" (red) or
// "_B" (blue), the number (robot_channel) -- QF_VISION_B4, QF_JOINT_TARGETS_R2, QF_TRUTH_R2,
// and its team messages: what it sends on QF_TEAM_R2, what the (simulated) wireless
// delivers to it on QF_TEAM_IN_R2.
inline constexpr const char* kTeam = "QF_TEAM";             // team_t, 5 Hz per robot
inline constexpr const char* kTeamIn = "QF_TEAM_IN";        // team_t, its team-mates' messages
inline constexpr const char* kGameState = "QF_GAME_STATE";  // game_state_t, 2 Hz and on changes

/// A match robot's own channel: `base` + "_R" or "_B" (team 0 red, 1 blue) + its number.
inline std::string robot_channel(const char* base, int team, int number) {
  return std::string(base) + (team == 0 ? "_R" : "_B") + std::to_string(number);
}

// The default bus keeps traffic on this host: UDP multicast with TTL 0.
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";
// In-process bus for lockstep runs and tests.
inline constexpr const char* kInProcessLcmUrl = "memq://";

}  // namespace quadfuzz::channels
