// One walking robot's frame for the particle filter's benchmarks (bench_localisation,
// localisation_step_loop): from (-1.0, 0.5) m facing 0.3 rad, the sky-blue-over-pink beacon,
// the pink-over-sky-blue one and the sky-blue goal, and six points of the halfway line
// (x = 0, y from 0.4 to 0.9 m) in the body frame there.
#pragma once

#include <array>
#include <cmath>

#include "quadfuzz/localisation/particle_filter.hpp"

namespace quadfuzz::bench {

inline constexpr localisation::Observation kFrameLandmarks[3] = {
    {2, 0.28f, 2.7f}, {0, -1.05f, 3.5f}, {4, -0.45f, 0}};

inline std::array<localisation::LinePoint, 6> frame_line_points() {
  std::array<localisation::LinePoint, 6> p{};
  for (int i = 0; i < 6; ++i) {
    const float dx = 1.0f, dy = 0.4f + 0.1f * static_cast<float>(i) - 0.5f;
    p[static_cast<size_t>(i)] = {std::cos(0.3f) * dx + std::sin(0.3f) * dy,
                                 -std::sin(0.3f) * dx + std::cos(0.3f) * dy};
  }
  return p;
}

}  // namespace quadfuzz::bench
