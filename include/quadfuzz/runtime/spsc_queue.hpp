// A bounded first-in first-out hand-over between one writer thread and one reader thread,
// lock-free and wait-free on both sides, fixed memory (N slots, no heap), with two 32-bit
// atomics (lock-free on mips32 too). Where every value counts, not only the newest (the
// team messages from several team-mates: runtime::TripleBuffer would keep one of them). A
// push into a full queue is refused and the value dropped; the writer counts it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace quadfuzz::runtime {

template <class T, uint32_t N>
class SpscQueue {
  static_assert(N >= 1 && N < (1u << 30), "a capacity of 1 .. 2^30 - 1 values");
  static_assert(std::atomic<uint32_t>::is_always_lock_free, "needs a lock-free 32-bit atomic");

 public:
  /// Writer side: false (and v dropped) if the queue is full.
  bool push(const T& v) noexcept {
    const uint32_t tail = tail_.load(std::memory_order_relaxed);
    const uint32_t next = (tail + 1) % kSlots;
    if (next == head_.load(std::memory_order_acquire)) return false;
    buf_[tail] = v;
    tail_.store(next, std::memory_order_release);
    return true;
  }
  /// Reader side: true and the oldest value if one is waiting.
  bool pop(T& out) noexcept {
    const uint32_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_.load(std::memory_order_acquire)) return false;
    out = buf_[head];
    head_.store((head + 1) % kSlots, std::memory_order_release);
    return true;
  }
  static constexpr uint32_t capacity() noexcept { return N; }

 private:
  static constexpr uint32_t kSlots = N + 1;  // one slot stays empty: full and empty differ
  std::array<T, kSlots> buf_{};
  std::atomic<uint32_t> head_{0};  // the next to pop (the reader moves it)
  std::atomic<uint32_t> tail_{0};  // the next free slot (the writer moves it)
};

}  // namespace quadfuzz::runtime
