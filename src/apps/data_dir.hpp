// Where the programs find their shipped data -- config/ (scenarios, FLCs, the step model,
// the robot's parameters) and models/ (the URDF): share/quadfuzz/ beside the program's bin/.
// In an install prefix that is the installed copy (cmake --install), in a build tree the
// source tree's folders linked there at configure time; so an installed program runs from
// its prefix alone. QUADFUZZ_DATA_DIR overrides both.
#pragma once

#include <string>

namespace quadfuzz::apps {

/// The data directory (no trailing slash).
std::string data_dir();
/// A file in it: data_path("config/robot.toml").
std::string data_path(const std::string& relative);

}  // namespace quadfuzz::apps
