// Faults of the distributed mode's bus (scenario [faults] bus_*): the simulator node passes
// every message it publishes on the bus (vision_t, joint_state_t, truth_t) and every one it
// receives (joint_targets_t, behavior_t) through one of these, so that the controller's
// links see LCM messages lost, delivered twice, delayed, or reordered (held behind the next
// message on the same channel) -- the bytes as they were, for the receiver's own decoding
// and sequence checks to deal with. The LCM log keeps what the simulator produced. Time is
// the simulator's (a delay does not run out while the simulator is paused). Host side.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "quadfuzz/scenario/scenario.hpp"

namespace quadfuzz::runtime {

/// What one direction's faults did (in the distributed summary as "bus_faults").
struct BusFaultCounters {
  int64_t passed = 0;  // messages offered
  int64_t dropped = 0, duplicated = 0, delayed = 0, reordered = 0;
};

class BusFaults {
 public:
  /// `stream` tells the directions apart: each has its own random stream for a seed.
  BusFaults(const scenario::FaultSpec& spec, uint64_t world_seed, uint64_t stream)
      : spec_(spec),
        rng_((spec.seed != 0 ? spec.seed : world_seed ^ 0xB05ull) +
             0x9E3779B97F4A7C15ull * stream) {}

  /// One message through the faults: `deliver(channel, data, size)` for each copy that goes
  /// now, in order (none; this one; this one twice; this one and the one held behind it).
  /// Delayed ones wait for release().
  template <class Deliver>
  void pass(const std::string& channel, const void* data, int size, int64_t now_us,
            Deliver&& deliver) {
    ++c_.passed;
    if (!spec_.bus_any()) {
      deliver(channel, data, size);
      return;
    }
    // Every draw is made for every message, so one fault's rate does not shift another's.
    const double drop = u_(rng_), dup = u_(rng_), delay = u_(rng_), reorder = u_(rng_);
    auto held = behind_.find(channel);
    const bool has_held = held != behind_.end();
    if (drop < spec_.bus_drop) {
      ++c_.dropped;
      return;  // one held behind it waits for the next
    }
    const auto* p = static_cast<const unsigned char*>(data);
    if (delay < spec_.bus_delay) {
      ++c_.delayed;
      delayed_.push_back(
          {now_us + static_cast<int64_t>(spec_.bus_delay_s * 1e6), channel, {p, p + size}});
      return;
    }
    if (reorder < spec_.bus_reorder && !has_held) {
      ++c_.reordered;
      behind_.emplace(channel, std::vector<unsigned char>(p, p + size));
      return;
    }
    deliver(channel, data, size);
    if (has_held) {
      deliver(channel, held->second.data(), static_cast<int>(held->second.size()));
      behind_.erase(held);
    }
    if (dup < spec_.bus_duplicate) {
      ++c_.duplicated;
      deliver(channel, data, size);
    }
  }

  /// Delivers every delayed message whose time has come, oldest first.
  template <class Deliver>
  void release(int64_t now_us, Deliver&& deliver) {
    while (!delayed_.empty() && delayed_.front().due_us <= now_us) {
      const Delayed d = std::move(delayed_.front());
      delayed_.pop_front();
      deliver(d.channel, d.bytes.data(), static_cast<int>(d.bytes.size()));
    }
  }

  const BusFaultCounters& counters() const { return c_; }

 private:
  struct Delayed {
    int64_t due_us;
    std::string channel;
    std::vector<unsigned char> bytes;
  };
  scenario::FaultSpec spec_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  std::deque<Delayed> delayed_;  // due times in order: one delay for all
  std::map<std::string, std::vector<unsigned char>> behind_;  // per channel, held for reordering
  BusFaultCounters c_;
};

}  // namespace quadfuzz::runtime
