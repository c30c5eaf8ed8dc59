// The local map (Hu & Gu's hybrid architecture): where the ball and the opponent goal were
// last seen, in the body frame, aged and carried along with odometry, so that a short
// dropout -- or the head looking away at the goal -- does not reset a behaviour.
// Fixed-size state; every function noexcept and allocation-free.
#pragma once

#include <array>
#include <cstdint>

#include "quadfuzz/behaviors/perception.hpp"

namespace quadfuzz::behaviors {

/// The motion the map carries its objects along (AttackerInput): the gait's paws on the
/// ground, or its commanded velocity, half a cycle ahead of the body in a trot -- what the
/// shipped learned FLCs and the behaviours' thresholds were made with (docs/localisation.md
/// §2 has both measured).
enum class MapOdometry : uint8_t { kCommanded, kStance };

struct LocalMapParams {
  double ball_diameter_m = 0.084;
  double goal_width_m = 0.8;
  double focal_px = 192.0;      // the camera's focal length, px (pinhole)
  double ball_gain = 0.5;       // weight of a new ball observation against the map
  double goal_gain = 0.5;       // and of a new goal observation
  double ball_forget_s = 4.0;   // older than this: the ball is unknown (unless held: push_x_m)
  double goal_forget_s = 20.0;  // older than this: the goal is unknown
  double ball_z_m = -0.07;      // the ball's centre below the body centre: prior, m
  // The ball's motion (ball_motion()): a straight-line fit over the raw sightings of the last
  // velocity_window_s (of the LocalMap::kSightings kept: 0.8 s at 30 frames/s), known from
  // velocity_min_sightings (at least 3) spanning velocity_min_span_s.
  double velocity_window_s = 0.6;
  int velocity_min_sightings = 6;
  double velocity_min_span_s = 0.25;
  MapOdometry odometry = MapOdometry::kCommanded;
  // The ball cannot pass through the robot: an unseen ball in front that the odometry carries
  // behind push_x_m (the chest's front plus the ball's radius), within push_half_width_m of
  // the axis, is being pushed and stays at push_x_m (0: off, carried through).
  double push_x_m = 0.15;
  double push_half_width_m = 0.1;
  HeadGeometry head;
  // The other robots seen (a match; obstacles()): placed from their apparent width (the
  // league's robots about robot_width_m wide), a sighting within obstacle_merge_m of one
  // remembered of its team replaces it, forgotten after obstacle_forget_s.
  double robot_width_m = 0.2;
  double obstacle_merge_m = 0.3;
  double obstacle_forget_s = 2.0;
  friend bool operator==(const LocalMapParams&, const LocalMapParams&) = default;
};

/// One remembered object, body frame (+x forward, +y left; from the body centre), m.
struct Landmark {
  bool known = false;
  double x_m = 0, y_m = 0;
  double age_s = 0;  // since it was last seen
  double bearing_rad() const noexcept;
  double distance_m() const noexcept;
};

/// Another robot remembered (body frame, m): its team's colour (0 red, 1 blue).
struct Obstacle {
  bool known = false;
  int8_t team = 0;
  double x_m = 0, y_m = 0;
  double age_s = 0;  // since it was last seen
};

/// The ball's motion over the ground, body frame of now (m, m/s): where the fit puts it now
/// and its velocity (the body's own motion taken out by the odometry).
struct BallMotion {
  bool known = false;
  double x_m = 0, y_m = 0;
  double vx_m_s = 0, vy_m_s = 0;
  // The standard error of each velocity component, from the fit's residuals (the scatter of
  // the sightings about the line, pooled over x and y): a ball at rest seen from afar has a
  // velocity of this order from the noise alone.
  double velocity_se_m_s = 0;
  int sightings = 0;  // the fit's
};

class LocalMap {
 public:
  /// The raw ball sightings kept for ball_motion() (at 30 frames/s, 0.8 s).
  static constexpr int kSightings = 24;
  explicit LocalMap(const LocalMapParams& params = {}) noexcept
      : p_(params), ball_z_m_(params.ball_z_m) {}
  /// Frames are taken in the order of their numbers: one not newer than the last taken (a
  /// frame delivered twice, or late behind its successor) is counted and ignored -- unless it
  /// lies more than this many frames back, which is a restarted camera or simulator (or a
  /// forged frame number before it): a new sequence, taken. 1 s at 30 frames/s.
  static constexpr int32_t kRestartFrames = 30;

  /// Fuses one exposure; true if it was taken. An invalid one (see is_valid()) and one out
  /// of sequence (above) are counted and ignored.
  bool observe(const VisionFrame& v) noexcept;
  /// Carries the map along the body's motion and ages it by dt_s.
  void propagate(const Odometry& o, double dt_s) noexcept;
  void reset() noexcept;

  const Landmark& ball() const noexcept { return ball_; }
  const Landmark& goal() const noexcept { return goal_; }
  /// The ball's apparent size predicted from its remembered distance (the FLC's s2), px;
  /// 0 when the ball is unknown.
  double ball_px() const noexcept;
  /// The size the ball would have at (x, y) (body frame, on the ground), px.
  double ball_px_at(double x_m, double y_m) const noexcept;
  /// Direction of the remembered ball's centre from the camera (at `head`), body axes.
  Direction ball_from_camera(const HeadAngles& head) const noexcept;
  /// The ball's velocity from its sightings (LocalMapParams::velocity_*): a least-squares
  /// line through the raw positions of the window, each carried along the odometry like the
  /// map. Unknown with too few sightings or too short a span (a ball just found).
  BallMotion ball_motion() const noexcept;
  /// The other robots seen lately (known ones; at most kMaxObstacles, the oldest replaced).
  static constexpr int kMaxObstacles = 8;
  const std::array<Obstacle, kMaxObstacles>& obstacles() const noexcept { return obstacles_; }
  /// True if the ball was in the last valid exposure.
  bool ball_in_view() const noexcept { return ball_in_view_; }
  /// True while the unseen ball is held against the chest by the push (push_x_m): the
  /// odometry carried it there and it has not been seen since, nor left it.
  bool ball_held() const noexcept { return ball_held_; }
  uint32_t rejected_frames() const noexcept { return rejected_; }
  /// Frames ignored as duplicated or out of order (see kRestartFrames).
  uint32_t stale_frames() const noexcept { return stale_; }
  const LocalMapParams& params() const noexcept { return p_; }

 private:
  LocalMapParams p_;
  Landmark ball_, goal_;
  double ball_z_m_;  // the ball centre's height in the body frame, estimated
  HeadAngles head_;  // at the last exposure
  bool ball_in_view_ = false;
  bool ball_held_ = false;
  uint32_t rejected_ = 0, stale_ = 0;
  bool have_frame_ = false;  // the sequence: the number of the last frame taken
  int32_t last_frame_ = 0;
  // Raw ball sightings (body frame of now, and the clock then) for ball_motion(): a ring.
  struct Sighting {
    double x_m = 0, y_m = 0, t_s = 0;
  };
  std::array<Sighting, kSightings> sightings_{};
  int num_sightings_ = 0, next_sighting_ = 0;
  double clock_s_ = 0;  // the time propagated since the start
  std::array<Obstacle, kMaxObstacles> obstacles_{};
};

}  // namespace quadfuzz::behaviors
