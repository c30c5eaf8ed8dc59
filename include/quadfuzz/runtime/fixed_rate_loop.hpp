// A periodic task on the monotonic clock with absolute deadlines (clock_nanosleep with
// TIMER_ABSTIME: no drift), measuring its period, jitter and runtime and counting overruns.
// After an overrun the next deadline is the next one still in the future: missed periods
// are counted, never run in a burst. The loop itself never allocates, locks or prints.
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>

#include "quadfuzz/runtime/timing_stats.hpp"

namespace quadfuzz::runtime {

int64_t monotonic_ns() noexcept;

class FixedRateLoop {
 public:
  explicit FixedRateLoop(int64_t period_ns) noexcept : period_ns_(period_ns), stats_(period_ns) {}

  /// Calls tick(index) once per period until stop is set or max_ticks (if > 0) ticks ran.
  template <class Tick>
  void run(Tick&& tick, const std::atomic<bool>& stop, uint64_t max_ticks = 0) noexcept {
    int64_t next = monotonic_ns() + period_ns_;
    int64_t last_wake = -1;
    for (uint64_t i = 0; !stop.load(std::memory_order_relaxed); ++i) {
      if (max_ticks > 0 && i >= max_ticks) break;
      sleep_until(next);
      const int64_t wake = monotonic_ns();
      if (last_wake >= 0) {
        const int64_t period = wake - last_wake;
        stats_.period.record(period);
        stats_.jitter.record(period > period_ns_ ? period - period_ns_ : period_ns_ - period);
      }
      last_wake = wake;
      tick(i);
      const int64_t end = monotonic_ns();
      stats_.runtime.record(end - wake);
      ++stats_.ticks;
      next += period_ns_;
      if (end > next) {
        ++stats_.overruns;
        const int64_t missed = (end - next) / period_ns_ + 1;
        stats_.missed_periods += static_cast<uint64_t>(missed);
        next += missed * period_ns_;
      }
    }
  }

  const TimingStats& stats() const noexcept { return stats_; }
  int64_t period_ns() const noexcept { return period_ns_; }

 private:
  static void sleep_until(int64_t t_ns) noexcept;
  int64_t period_ns_;
  TimingStats stats_;
};

}  // namespace quadfuzz::runtime
