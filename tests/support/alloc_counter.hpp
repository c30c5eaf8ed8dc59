// Counts heap allocations made by this thread between start() and stop(), through a
// replacement of every global operator new (plain, nothrow, aligned; linked into a test
// binary via alloc_counter.cpp). Direct malloc calls are not counted: replacing malloc would
// fight the sanitizers' own interposition; the code under test uses no malloc.
#pragma once

#include <cstddef>

namespace quadfuzz::test {

struct AllocCounter {
  static void start() noexcept;
  /// Allocations since start().
  static std::size_t stop() noexcept;
};

}  // namespace quadfuzz::test
