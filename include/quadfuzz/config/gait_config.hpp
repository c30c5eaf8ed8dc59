// The gait's parameters from a file (config/gait.toml): the cycle and its pattern, the stance
// (body height and tilt, the paws' neutral points front and hind), the lift, what each
// one-step command means, the velocity and stroke limits and the blending. Every key is
// optional: what a file does not name keeps the value it is read onto (gait::GaitParams{}, the
// compiled defaults, unless a base is given). Unknown keys and bad values are errors naming
// the file, the line and the key; the whole set must pass gait::GaitParams::validate().
//
// The tick (8 ms, the robot's joint frame) is not a gait parameter here: the controller's
// loop, the simulator's physics step and the messages are built on it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/gait/gait_params.hpp"

namespace quadfuzz::config {

struct GaitLoad {
  std::optional<gait::GaitParams> params;
  std::vector<std::string> errors;  // "FILE:LINE: section.key: expected ..."
};

/// Reads `text` (named `source` in errors) onto `base`.
GaitLoad parse_gait_params(const std::string& text, const std::string& source,
                           const gait::GaitParams& base = {});
GaitLoad load_gait_params(const std::string& path, const gait::GaitParams& base = {});
/// Every key a gait file may hold, dotted ("stance.height_m").
std::vector<std::string> gait_param_keys();
/// A gait file naming every key with `p`'s values (shortest text that reads back exactly),
/// after `header` (each line written as a comment).
std::string gait_params_toml(const gait::GaitParams& p, const std::string& header);

}  // namespace quadfuzz::config
