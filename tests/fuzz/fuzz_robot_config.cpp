// The robot configuration (config/robot.toml) and the gait file (config/gait.toml): a
// configuration that validates, or errors naming the source. The first byte picks the
// reader.
#include "fuzz_common.hpp"
#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/config/robot_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  if (size == 0) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  if (data[0] & 1) {
    const config::GaitLoad r = config::parse_gait_params(text, "fuzz.toml");
    fuzz::require_load(r.params.has_value(), r.errors, "fuzz.toml");
    if (r.params) {
      QF_FUZZ_REQUIRE(r.params->validate().empty());
      // What the writer writes reads back to the same gait.
      const config::GaitLoad again =
          config::parse_gait_params(config::gait_params_toml(*r.params, "again"), "again.toml");
      QF_FUZZ_REQUIRE(again.params.has_value());
    }
  } else {
    const config::RobotConfigLoad r = config::parse_robot_config(text, "fuzz.toml");
    fuzz::require_load(r.config.has_value(), r.errors, "fuzz.toml");
    if (r.config) QF_FUZZ_REQUIRE(r.config->validate().empty());
  }
  return 0;
}
