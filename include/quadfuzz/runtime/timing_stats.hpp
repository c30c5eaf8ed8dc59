// Timing statistics of a periodic task: fixed-size histograms (no heap), maxima, overruns.
#pragma once

#include <array>
#include <cstdint>

namespace quadfuzz::runtime {

/// Counts of values in equal bins [0, bins * width) plus one overflow count. Fixed size.
class Histogram {
 public:
  static constexpr int kBins = 8192;
  explicit Histogram(int64_t bin_width_ns = 1000) noexcept
      : width_ns_(bin_width_ns > 0 ? bin_width_ns : 1) {}
  void record(int64_t value_ns) noexcept {
    ++count_;
    if (value_ns < 0) value_ns = 0;
    const int64_t bin = value_ns / width_ns_;
    if (bin >= kBins)
      ++overflow_;
    else
      ++bins_[static_cast<size_t>(bin)];
    if (value_ns > max_ns_) max_ns_ = value_ns;
  }
  /// The value below which a fraction p of the records fall (upper bin edge), ns.
  /// Records beyond the last bin count as the maximum.
  int64_t percentile(double p) const noexcept;
  int64_t max_ns() const noexcept { return max_ns_; }
  uint64_t count() const noexcept { return count_; }
  uint64_t overflow() const noexcept { return overflow_; }
  int64_t bin_width_ns() const noexcept { return width_ns_; }

 private:
  int64_t width_ns_;
  std::array<uint32_t, kBins> bins_{};
  uint64_t count_ = 0, overflow_ = 0;
  int64_t max_ns_ = 0;
};

/// What a fixed-rate loop measures about itself.
struct TimingStats {
  explicit TimingStats(int64_t period_ns) noexcept
      : nominal_period_ns(period_ns),
        period(bin_width(period_ns)),
        jitter(fine_bin_width(period_ns)),
        runtime(fine_bin_width(period_ns)) {}
  int64_t nominal_period_ns;
  Histogram period;   // wake-to-wake time, ns
  Histogram jitter;   // |period - nominal|, ns
  Histogram runtime;  // time spent in the tick, ns
  uint64_t ticks = 0;
  uint64_t overruns = 0;        // ticks that ended after the next deadline
  uint64_t missed_periods = 0;  // deadlines skipped because of overruns

 private:
  // Two nominal periods over the histogram's bins.
  static int64_t bin_width(int64_t period_ns) noexcept {
    const int64_t w = 2 * period_ns / Histogram::kBins;
    return w > 0 ? w : 1;
  }
  // Jitter and runtime are small next to the period: bins four times finer.
  static int64_t fine_bin_width(int64_t period_ns) noexcept {
    const int64_t w = bin_width(period_ns) / 4;
    return w > 0 ? w : 1;
  }
};

}  // namespace quadfuzz::runtime
