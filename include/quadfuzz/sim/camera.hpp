// The robot's camera (docs/architecture.md §7): a pinhole model of the ERS-7's 208 x 160 px camera
// (56.9 x 45.2 deg field of view, f ~ 192 px) at 30 frames/s, with Gaussian noise on every
// reading and random dropouts. Pure geometry on poses: the world supplies the camera pose
// and the ball; the same model serves the step-model environment of the learners.
//
// Camera frame: +x along the optical axis, +y left, +z up. Bearings positive to the left,
// elevations positive up.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <span>

#include "quadfuzz/sim/robot_description.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::sim {

struct CameraSpec {
  double focal_px = 192.0;
  double hfov_rad = 56.9 * M_PI / 180, vfov_rad = 45.2 * M_PI / 180;
  double rate_hz = 30.0;
  double min_ball_px = 2.0;  // smaller than this is not detected
  // Noise and dropouts (every parameter is in the scenario file).
  double ball_px_sigma_rel = 0.05;  // relative sigma of the ball's pixel diameter
  double bearing_sigma_rad = 0.01;  // ball bearing and elevation
  double goal_bearing_sigma_rad = 0.02;
  double ball_dropout = 0.05, goal_dropout = 0.05;  // probability a detection is missed
  // Landmarks (both goals and the beacons): bearing and elevation sigma, the apparent size's
  // relative sigma, the chance one is missed, and per frame the chance of one false beacon
  // (random colours, anywhere in the image). A beacon smaller than min_landmark_px is not
  // seen; the goal posts hide what is behind them.
  double landmark_bearing_sigma_rad = 0.02, landmark_px_sigma_rel = 0.08;
  double landmark_dropout = 0.1, landmark_false_rate = 0.01;
  double min_landmark_px = 3.0;
  // The white field lines: line_columns scan columns spread evenly across the image (0: no
  // line points), each reporting where it crosses a painted line -- at most two crossings,
  // the nearest first -- while the line is at least min_line_px thick along the column and
  // within max_line_range_m of the camera; Gaussian noise on both angles, each point missed
  // with line_dropout, and per frame the chance of one false point (a white robot, a glint)
  // anywhere in the image's lower half.
  static constexpr int kMaxLineColumns = 6;
  int line_columns = 6;
  double line_sigma_rad = 0.01, line_dropout = 0.1, line_false_rate = 0.05;
  double min_line_px = 1.5, max_line_range_m = 3.0;
};

/// A landmark in one frame (vision_t's landmark_t): a beacon by its two colours (top over
/// bottom), a goal by its colour (both fields); the direction of its centre -- a beacon's
/// line between the two bands, a goal's mouth at half height -- and its apparent size: a
/// beacon's two bands' height, a goal's width, px.
struct LandmarkReading {
  // A post: a goal's, on the left or right of its mouth as seen from the pitch.
  enum class Kind : int8_t { kBeacon = 0, kGoal = 1, kPostLeft = 2, kPostRight = 3 };
  Kind kind = Kind::kBeacon;
  Colour top = Colour::kPink, bottom = Colour::kPink;
  double bearing_rad = 0, elevation_rad = 0, size_px = 0;
};

/// Another robot as the camera sees it: its team's colour (the league's red or blue
/// uniforms), the direction of its body's centre and its apparent width, px.
struct RobotReading {
  int8_t team = 0;  // 0 red, 1 blue (vision_t's robot_seen_t)
  double bearing_rad = 0, elevation_rad = 0, size_px = 0;
};

/// Another robot in the camera's world: a vertical cylinder round its body (what hides the
/// ball and the landmarks behind it, and what the camera reports of it), field frame.
struct RobotObstacle {
  double x_m = 0, y_m = 0;
  int8_t team = 0;
  double radius_m = 0.1, height_m = 0.28;
};

/// A point of a white field line: the direction, in the camera frame, where a scan column
/// crosses the line's middle.
struct LinePointReading {
  double bearing_rad = 0, elevation_rad = 0;
};

struct VisionReading {
  int64_t utime = 0;
  bool ball_seen = false;
  double ball_px = 0, ball_bearing_rad = 0, ball_elevation_rad = 0;
  bool goal_seen = false;
  double goal_bearing_rad = 0, goal_width_px = 0;
  static constexpr int kMaxLandmarks = 8;
  std::array<LandmarkReading, kMaxLandmarks> landmarks{};
  int num_landmarks = 0;
  static constexpr int kMaxRobots = 4;  // the nearest ones
  std::array<RobotReading, kMaxRobots> robots{};
  int num_robots = 0;
  static constexpr int kMaxLinePoints = 2 * CameraSpec::kMaxLineColumns;
  std::array<LinePointReading, kMaxLinePoints> line_points{};  // column by column
  int num_line_points = 0;
};

/// What the camera would see without noise (the geometry alone). `robots`: the other robots
/// (a match); each hides what is behind it and is reported while its centre is in view.
VisionReading observe_exact(const CameraSpec& cam, const Pose& camera_in_field, const Vec3& ball,
                            double ball_radius_m, const FieldSpec& field,
                            std::span<const RobotObstacle> robots = {});

/// A camera with its own random stream: observe() adds noise and dropouts to the exact view.
class Camera {
 public:
  /// The camera's stream for a run of `run_seed` (the world's seed, or a trial's): its own,
  /// apart from the physics' and the learners' streams of the same seed.
  static uint64_t seed_for(uint64_t run_seed) { return run_seed ^ 0x9e3779b97f4a7c15ull; }
  Camera(const CameraSpec& spec, uint64_t seed)
      : spec_(spec),
        rng_(seed),
        landmark_rng_(seed ^ 0x6a09e667f3bcc908ull),
        robot_rng_(seed ^ 0xbb67ae8584caa73bull),
        line_rng_(seed ^ 0x3c6ef372fe94f82bull) {}
  VisionReading observe(const Pose& camera_in_field, const Vec3& ball, double ball_radius_m,
                        const FieldSpec& field, int64_t utime,
                        std::span<const RobotObstacle> robots = {});
  const CameraSpec& spec() const { return spec_; }
  /// Exposure time of frame n, microseconds (frames at exactly rate_hz from 0).
  int64_t frame_utime(int64_t n) const {
    return static_cast<int64_t>(static_cast<double>(n) * 1e6 / spec_.rate_hz);
  }

 private:
  CameraSpec spec_;
  std::mt19937_64 rng_;
  std::mt19937_64 landmark_rng_;  // the landmarks' own: adding them left the ball's noise as it was
  std::mt19937_64 robot_rng_;     // the other robots' sightings' (drawn only in a match)
  std::mt19937_64 line_rng_;  // the field lines' (adding them left every other stream as it was)
};

}  // namespace quadfuzz::sim
