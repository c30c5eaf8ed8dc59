// The robot's pose on the pitch for the behaviours (docs/localisation.md): the camera's
// landmark sightings turned into body-frame bearings and ranges through the head chain,
// the gait's odometry gathered between frames, both fed to the particle filter
// (localisation::ParticleFilter), and the white lines' points put on the ground. A sighting
// with a non-finite number, a size of zero or a name the map does not know is refused and
// counted, never fed to the filter.
// noexcept, no heap.
#pragma once

#include <cstdint>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/localisation/particle_filter.hpp"

namespace quadfuzz::behaviors {

struct LocaliserParams {
  bool enabled = true;
  localisation::FieldMap field = localisation::FieldMap::legged2005();
  localisation::FilterParams filter;
  // Goals are bearing-only: their width shrinks seen from the side, so a range from it
  // would be long everywhere but in front.
  bool goal_ranges = false;
  // The goals' posts (vision_t's GOAL_POST_LEFT and _RIGHT), each a bearing and a range from
  // its height: near a goal they fix the distance the goal's bearing alone leaves open.
  // False: ignored (neither used nor counted as refused), as before the posts were seen.
  bool goal_posts = true;
  // The field lines' points are put on the ground through the head chain from the body's
  // stance -- the ground below its centre and its tilt, nose down + (the gait's: the
  // controller sets them from its gait) -- and used out to max_line_range_m (the range's
  // error grows with its square). lines = false: none used.
  bool lines = true;
  double body_height_m = 0.115, body_tilt_rad = 0;
  double max_line_range_m = 1.5;
  // A side step turns the body, which the paws' odometry does not see: the filter's motion
  // takes dtheta + turn_per_sideways_rad_m x dy (the body's turn from sideways motion in
  // `quadfuzz identify --json`'s stance scale matrix: -0.72 rad per m; docs/localisation.md,
  // "The odometry"). 0: the odometry as it is (before 2026-12-25, latest).
  double turn_per_sideways_rad_m = -0.72;
  friend bool operator==(const LocaliserParams&, const LocaliserParams&) = default;
};

struct LocaliserCounts {
  int32_t frames = 0;         // frames with at least one usable sighting
  int32_t beacon_frames = 0;  // ... with at least one beacon among them
  int32_t used = 0;           // sightings fed to the filter (landmarks and line points)
  int32_t rejected = 0;       // refused: non-finite, no size, or unknown to the map
  int32_t line_points = 0;    // line points on the ground within range (before the filter's cap)
};

class Localiser {
 public:
  Localiser(const LocaliserParams& p, const HeadGeometry& head, double focal_px) noexcept;
  /// The body's motion over one tick (gathered until the next frame).
  void move(const Odometry& o) noexcept;
  /// One camera frame: the motion since the last, then its sightings.
  void observe(const VisionFrame& v) noexcept;
  /// Believe the robot is at (x, y, heading) give or take sigma_m and sigma_rad (a robot
  /// put on its kick-off place by the referee); the motion not yet fed is dropped.
  void reset_to(double x_m, double y_m, double heading_rad, double sigma_m,
                double sigma_rad) noexcept;
  /// The estimate, the motion since the last frame included. The filter's estimate is
  /// worked out once per change of the filter (a frame, a reset), not once per call: a
  /// decision asks several times, and a disabled localiser's filter never changes.
  localisation::PoseEstimate pose() const noexcept;
  const LocaliserCounts& counts() const noexcept { return counts_; }
  const localisation::ParticleFilter& filter() const noexcept { return filter_; }
  bool enabled() const noexcept { return p_.enabled; }
  /// A camera-frame direction's point on the ground (body frame, below its centre), through
  /// the head chain and the body's stance; false if the ray meets the ground beyond
  /// max_line_range_m or not at all.
  bool on_ground(const HeadAngles& head, const Direction& in_camera,
                 localisation::LinePoint& out) const noexcept;

 private:
  LocaliserParams p_;
  HeadGeometry head_;
  double focal_px_;
  localisation::ParticleFilter filter_;
  Odometry pending_;  // body frame at the last frame
  LocaliserCounts counts_;
  mutable localisation::PoseEstimate estimate_{};  // filter_.estimate(), while fresh
  mutable bool estimate_fresh_ = false;
};

}  // namespace quadfuzz::behaviors
