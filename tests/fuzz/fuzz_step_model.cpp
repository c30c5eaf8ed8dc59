// The step model's reader (TOML): a model or errors naming the source.
#include "fuzz_common.hpp"
#include "quadfuzz/learning/step_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  const learning::StepModelLoad r =
      learning::StepModel::from_toml(fuzz::text(data, size), "fuzz.toml");
  QF_FUZZ_REQUIRE(r.model.has_value() == r.errors.empty());
  for (const std::string& e : r.errors)
    QF_FUZZ_REQUIRE(e.rfind("fuzz.toml", 0) == 0);
  return 0;
}
