// The scenario reader: any text is a scenario whose start the simulator can take, or errors
// naming the source.
#include "fuzz_common.hpp"
#include "quadfuzz/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  const scenario::ScenarioLoad r =
      scenario::parse_scenario(fuzz::text(data, size), "fuzz.toml", "/nonexistent", "robot.urdf");
  fuzz::require_load(r.scenario.has_value(), r.errors, "fuzz.toml");
  if (r.scenario) {
    QF_FUZZ_REQUIRE(
        sim::start_problems(r.scenario->world, r.scenario->robot, r.scenario->ball).empty());
    QF_FUZZ_REQUIRE(r.scenario->task.payoff.validate().empty());
  }
  return 0;
}
