// The FLL reader: any text is an FLC spec that validates or a list of errors, each naming
// the source; a spec it accepts writes back to FLL that reads to the same spec.
#include "fuzz_common.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  const fuzzy::FllResult r = fuzzy::parse_fll(fuzz::text(data, size), "fuzz.fll");
  fuzz::require_load(r.spec.has_value(), r.errors, "fuzz.fll");
  if (r.spec) {
    QF_FUZZ_REQUIRE(fuzzy::validate(*r.spec).empty());
    const fuzzy::FllResult again = fuzzy::parse_fll(fuzzy::write_fll(*r.spec), "again.fll");
    QF_FUZZ_REQUIRE(again.spec.has_value());
    QF_FUZZ_REQUIRE(*again.spec == *r.spec);
  }
  return 0;
}
