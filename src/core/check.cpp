#include "quadfuzz/core/check.hpp"

#include <cstdio>
#include <cstdlib>

namespace quadfuzz::core {

void check_failed(const char* condition, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace quadfuzz::core
