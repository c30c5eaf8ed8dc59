// Each sample message (sample_messages.hpp) encoded, as "TYPE HEX" lines: the byte-order
// check of the message encoding. make_lcm_golden writes the lines on the host into
// tests/lcmtypes/data/encoded_golden.txt; test_lcm_golden recomputes them on every target
// (little- and big-endian) and expects the same bytes. LCM encodes big-endian whatever the
// host, so the table is the same everywhere; no NaN among the fields (NaN bit patterns
// differ across targets).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sample_messages.hpp"

namespace quadfuzz::test {

template <class Msg>
std::string hex_of(const Msg& m) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (unsigned char c : encode(m)) {
    s += digits[c >> 4];
    s += digits[c & 15];
  }
  return s;
}

inline std::vector<std::pair<std::string, std::string>> encoded_samples() {
  return {{"vision_t", hex_of(sample_vision())},
          {"step_command_t", hex_of(sample_step_command())},
          {"joint_targets_t", hex_of(sample_joint_targets())},
          {"joint_state_t", hex_of(sample_joint_state())},
          {"truth_t", hex_of(sample_truth())},
          {"behavior_t", hex_of(sample_behavior())},
          {"learning_t", hex_of(sample_learning())},
          {"team_t", hex_of(sample_team())},
          {"game_state_t", hex_of(sample_game_state())}};
}

}  // namespace quadfuzz::test
