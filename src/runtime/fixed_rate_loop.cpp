#include "quadfuzz/runtime/fixed_rate_loop.hpp"

#include <cerrno>

namespace quadfuzz::runtime {

int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void FixedRateLoop::sleep_until(int64_t t_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

int64_t Histogram::percentile(double p) const noexcept {
  if (count_ == 0) return 0;
  const double target = p * static_cast<double>(count_);
  uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<size_t>(b)];
    if (static_cast<double>(seen) >= target) {
      const int64_t edge = (b + 1) * width_ns_;
      return edge < max_ns_ ? edge : max_ns_;
    }
  }
  return max_ns_;
}

}  // namespace quadfuzz::runtime
