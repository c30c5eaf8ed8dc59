// Counts heap allocations made by this thread between start() and stop(), through a
// replacement of the global operator new (linked into a test binary via alloc_counter.cpp).
#pragma once

#include <cstddef>

namespace quadfuzz::test {

struct AllocCounter {
  static void start() noexcept;
  /// Allocations since start().
  static std::size_t stop() noexcept;
};

}  // namespace quadfuzz::test
