// Fault injection between the simulated body and the controller (scenario [faults],
// scenario::FaultSpec): frames lost, lost in bursts, delivered twice, held back a frame
// (reordered), false ball detections; one servo weak, stuck or dead from a given time; the
// controller silent for a while. runtime::SimBody owns one, so lockstep runs and the
// distributed simulator node see the same faults for a seed. Host side.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <utility>

#include <quadfuzz/vision_t.hpp>

#include "quadfuzz/scenario/scenario.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::runtime {

/// What the faults did in a run (in every JSON summary as "faults").
struct FaultCounters {
  int64_t vision_dropped = 0;  // frames lost (bursts included)
  int64_t vision_burst_dropped = 0;
  int64_t vision_duplicated = 0;  // frames delivered a second time
  int64_t vision_delayed = 0;     // frames delivered after the next one
  int64_t false_balls = 0;        // frames that reported a ball the camera did not see
  int64_t silent_ticks = 0;       // controller ticks without targets (the controller silent)
  bool servo_failed = false;      // the servo fault has begun
};

class FaultInjector {
 public:
  /// `world_seed` seeds the faults' stream when the spec gives none.
  FaultInjector(const scenario::FaultSpec& spec, uint64_t world_seed);

  /// One captured frame through the faults: `deliver(frame)` for each frame the controller
  /// gets now, in order (none, this one, a held one and this one, or this one twice).
  template <class Deliver>
  void vision(vision_t frame, Deliver&& deliver) {
    if (!spec_.any()) {
      deliver(frame);
      return;
    }
    const double t = static_cast<double>(frame.utime) * 1e-6;
    const bool burst = spec_.vision_burst_every_s > 0 && spec_.vision_burst_s > 0 &&
                       t >= spec_.vision_burst_every_s &&
                       std::fmod(t, spec_.vision_burst_every_s) < spec_.vision_burst_s;
    // Every draw is made for every frame, so one fault's rate does not shift another's draws.
    const double drop = u_(rng_), dup = u_(rng_), delay = u_(rng_), fake = u_(rng_);
    const double px = u_(rng_), bearing = u_(rng_), elevation = u_(rng_);
    if (!frame.ball_seen && fake < spec_.false_ball) {
      frame.ball_seen = 1;
      frame.ball_px = 6 + 34 * px;              // 6 .. 40 px
      frame.ball_bearing_rad = -0.5 + bearing;  // within the field of view
      frame.ball_elevation_rad = -0.3 + 0.4 * elevation;
      ++c_.false_balls;
    }
    const std::optional<vision_t> held = std::exchange(held_, std::nullopt);
    if (burst || drop < spec_.vision_drop) {
      ++c_.vision_dropped;
      c_.vision_burst_dropped += burst ? 1 : 0;
      if (held) deliver(*held);  // its successor was lost: it goes out alone
      return;
    }
    if (delay < spec_.vision_delay && !held) {
      held_ = frame;  // goes out after the next frame
      ++c_.vision_delayed;
      return;
    }
    deliver(frame);
    if (held) deliver(*held);
    if (dup < spec_.vision_duplicate) {
      deliver(frame);
      ++c_.vision_duplicated;
    }
  }

  /// Whether the controller is silent at `utime` (counted once per call: once per tick).
  bool controller_silent(int64_t utime);
  /// Applies the servo fault to `world` once it is due.
  void servo(sim::World& world, int64_t utime);
  const FaultCounters& counters() const { return c_; }

 private:
  scenario::FaultSpec spec_;
  int servo_joint_ = -1;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  std::optional<vision_t> held_;
  FaultCounters c_;
};

}  // namespace quadfuzz::runtime
