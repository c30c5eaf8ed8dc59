// The step model's reader (TOML): a model or errors naming the source.
#include "fuzz_common.hpp"
#include "quadfuzz/learning/step_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  const learning::StepModelLoad r =
      learning::StepModel::from_toml(fuzz::text(data, size), "fuzz.toml");
  fuzz::require_load(r.model.has_value(), r.errors, "fuzz.toml");
  return 0;
}
