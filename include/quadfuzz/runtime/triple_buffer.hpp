// Latest-value hand-over between one writer thread and one reader thread, lock-free and
// wait-free on both sides, with a single 32-bit atomic (lock-free on mips32 too). The
// reader gets the newest complete value; older ones are overwritten, never queued.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace quadfuzz::runtime {

template <class T>
class TripleBuffer {
 public:
  /// Writer side: publishes a copy of v. Returns false if it replaced a value the reader
  /// had not read yet (that value is gone).
  bool write(const T& v) noexcept {
    buf_[write_] = v;
    const uint32_t prev = shared_.exchange(write_ | kFresh, std::memory_order_acq_rel);
    write_ = prev & kIndexMask;
    return (prev & kFresh) == 0;
  }
  /// Reader side: true and the newest value if one arrived since the last read.
  bool read(T& out) noexcept {
    if ((shared_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const uint32_t prev = shared_.exchange(read_, std::memory_order_acq_rel);
    read_ = prev & kIndexMask;
    out = buf_[read_];
    return true;
  }

 private:
  static constexpr uint32_t kFresh = 4, kIndexMask = 3;
  static_assert(std::atomic<uint32_t>::is_always_lock_free, "needs a lock-free 32-bit atomic");
  std::array<T, 3> buf_{};
  std::atomic<uint32_t> shared_{0};
  uint32_t write_ = 1;  // writer-owned
  uint32_t read_ = 2;   // reader-owned
};

}  // namespace quadfuzz::runtime
