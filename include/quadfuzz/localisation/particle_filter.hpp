// Monte-Carlo localisation (docs/localisation.md): a particle filter over the body's pose on
// the pitch (x, y, heading), the gait's odometry its motion model, landmark bearings and
// ranges its sensor model (a mixture with a floor, so one false detection cannot wipe the
// particles out). Lost -- the readings' likelihood falls well below its long-run level --
// it resets part of the particles from what is seen (Lenser & Veloso's sensor resetting,
// with Thrun's slow and fast averages deciding how many): a kidnapped robot finds itself.
//
// Float arithmetic (the on-robot targets' FPUs are single precision), fixed memory (at most
// kMaxParticles, in the object), no heap, no exceptions, its own random stream: the same
// readings give the same estimate on every target.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "quadfuzz/localisation/field_map.hpp"

namespace quadfuzz::localisation {

/// One landmark reading in the body frame.
struct Observation {
  int landmark = -1;      // index into the FieldMap
  float bearing_rad = 0;  // + left
  float range_m = 0;      // <= 0: bearing only
};

/// A point of a white field line on the ground, in the body frame (origin below the body's
/// centre, +x ahead, +y left), m.
struct LinePoint {
  float x_m = 0, y_m = 0;
};

struct PoseEstimate {
  float x_m = 0, y_m = 0, heading_rad = 0;
  float sigma_m = 0;            // the particles' spread in position (root of the trace), m
  float sigma_heading_rad = 0;  // circular spread of their headings, rad
};

/// The body-frame point (x_m, y_m) (+x ahead, +y left) on the pitch as `pose` puts it.
inline void to_field(const PoseEstimate& pose, double x_m, double y_m, double& field_x_m,
                     double& field_y_m) noexcept {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  field_x_m = pose.x_m + c * x_m - s * y_m;
  field_y_m = pose.y_m + s * x_m + c * y_m;
}

struct FilterParams {
  int particles = 200;
  // Motion noise per prediction: a share of each component of the motion plus a floor.
  float odo_sigma_rel = 0.25f, odo_floor_m = 0.01f, odo_floor_rad = 0.015f;
  // The sensor model: Gaussian in bearing and in relative range, with a floor (outliers).
  float bearing_sigma_rad = 0.05f, range_sigma_rel = 0.06f, outlier = 0.05f;
  // Sensor resetting: the slow and fast averages' rates (of each reading's likelihood);
  // lost while the fast one is below lost_ratio of the slow one, or below lost_likelihood
  // (readings fitting a right pose score about 0.5), and then a share 1 - fast / (that
  // level) of the particles, at most max_reset, is drawn from the readings.
  float alpha_slow = 0.02f, alpha_fast = 0.3f, lost_ratio = 0.6f, lost_likelihood = 0.3f;
  float max_reset = 0.3f;
  // Whether a goal post's ranged reading may seed a reset alone (false: only with its goal's
  // other post in the same frame; beacons always do). A post and the goal's bearing fit two
  // poses mirrored about the line robot-post; seeded from one post while a false beacon had
  // spread the particles, the attacker's filter locked onto the mirror (0.7 m off, 49 deg)
  // in the paper's run. Two posts' ranges fit one pose on the pitch (the other is behind the
  // goal line).
  bool reset_from_posts = false;
  float margin_m = 0.4f;  // how far outside the lines a pose may be
  // The field lines' points: each a Gaussian in how far the point, put on the pitch by the
  // particle's pose, lies from the nearest line -- sigma line_sigma_m + line_sigma_per_m x
  // its range -- with its own floor; at most max_line_points a frame (spread over those
  // seen: neighbours on one line are not independent). lines = false: not used (and the
  // distance table not built).
  // They refine a pose the filter has, and never choose one: used only while the particles'
  // spread about their mean is within line_gate_m (lines repeat across the pitch; from
  // a wide spread they would settle it on a pose that merely fits some line).
  bool lines = true;
  float line_sigma_m = 0.05f, line_sigma_per_m = 0.1f, line_outlier = 0.1f;
  // A frame with fewer than min_line_points usable uses none: a real line crosses several
  // scan columns, a false detection (a white robot, a glint) is mostly one point alone.
  // And only after line_after_fits frames of landmarks in a row have found the pose right
  // (none asked for a reset): lines alike across the pitch would otherwise hold a wrong
  // pose against the resets that would mend it.
  int max_line_points = 6, min_line_points = 2, line_after_fits = 10;
  float line_gate_m = 0.5f;
  uint64_t seed = 1;
  friend bool operator==(const FilterParams&, const FilterParams&) = default;
};

class ParticleFilter {
 public:
  static constexpr int kMaxParticles = 256;
  ParticleFilter(const FieldMap& map, const FilterParams& params) noexcept;

  /// Spreads the particles over the whole pitch and every heading (nothing known).
  void reset_uniform() noexcept;
  /// Puts them around a known pose.
  void reset_to(float x_m, float y_m, float heading_rad, float sigma_m, float sigma_rad) noexcept;
  /// Moves every particle by the body's motion since the last call (body frame at its start).
  void predict(float dx_m, float dy_m, float dtheta_rad) noexcept;
  /// Weighs the particles by one frame's readings -- landmarks and field lines' points -- and
  /// resamples; readings naming no landmark of the map, or not finite, are skipped. Only the
  /// landmarks decide whether the robot is lost and seed the resets (a line point says little
  /// on its own). Returns how many were used.
  int update(const Observation* obs, int n, const LinePoint* lines = nullptr,
             int num_lines = 0) noexcept;
  /// The distance table's value at (x, y): how far the nearest line is, m (to 1 cm, within
  /// half a cell; beyond the table, its edge's). A large number when lines are off.
  float line_distance(float x_m, float y_m) const noexcept;

  PoseEstimate estimate() const noexcept;
  /// Particles drawn from readings (sensor resetting) since the start.
  int64_t reset_particles() const noexcept { return reset_particles_; }
  int size() const noexcept { return n_; }
  const FieldMap& map() const noexcept { return map_; }

 private:
  struct Particle {
    float x, y, h, w;
  };
  struct Rng {  // splitmix64: small, fast, the same on every target
    uint64_t s;
    uint64_t next() noexcept;
    float uniform() noexcept;  // [0, 1)
    float normal() noexcept;   // Box-Muller
  };
  bool from_reading(const Observation* obs, int n, Particle& p) noexcept;
  void uniform_particle(Particle& p) noexcept;

  void build_line_table() noexcept;
  float spread() const noexcept;  // the particles' position spread about their mean, m

  FieldMap map_;
  FilterParams params_;
  // The distance from each cell's centre to the nearest line, cm (at most 2.55 m), over the
  // pitch and 1 m beyond it: built once, so that weighing a line point is a look-up.
  static constexpr int kMaxTableCells = 20480;
  std::array<uint8_t, kMaxTableCells> table_{};
  int table_nx_ = 0, table_ny_ = 0;
  float table_x0_ = 0, table_y0_ = 0, table_cell_ = 0.05f;
  int n_;
  std::array<Particle, kMaxParticles> p_{}, next_{};
  Rng rng_;
  float w_slow_ = 0, w_fast_ = 0;
  int fit_streak_ = 0;  // landmark frames in a row that found the pose right (no reset)
  int64_t reset_particles_ = 0;
};

}  // namespace quadfuzz::localisation
