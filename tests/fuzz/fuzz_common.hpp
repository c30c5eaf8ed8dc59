// Shared by the libFuzzer targets (tests/fuzz/CMakeLists.txt): the input as text, and a
// property check that crashes the run -- libFuzzer keeps the input that broke it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace quadfuzz::fuzz {

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A broken property is a finding: say which and abort (libFuzzer saves the input).
#define QF_FUZZ_REQUIRE(cond)                                                          \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::fprintf(stderr, "%s:%d: property broken: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)

// A reader's answer: a result exactly when there is no error, and every error names the
// input's source.
inline void require_load(bool has_result, const std::vector<std::string>& errors,
                         const std::string& source) {
  QF_FUZZ_REQUIRE(has_result == errors.empty());
  for (const std::string& e : errors)
    QF_FUZZ_REQUIRE(e.rfind(source, 0) == 0);
}

}  // namespace quadfuzz::fuzz
