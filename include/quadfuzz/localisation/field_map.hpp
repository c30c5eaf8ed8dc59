// What the robot knows of the pitch before it looks (docs/localisation.md): the landmarks'
// positions in the field frame -- the league's two-colour beacons, both goals and their posts
// -- and how vision names them (a beacon by its top and bottom colours, a goal by its colour,
// a post by its goal's colour and its side). The
// field frame: origin at the centre spot, +x toward the opponent goal, +y left, metres.
// Fixed size, no heap: the map lives in the robot's controller.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace quadfuzz::localisation {

enum class Colour : int8_t { kPink = 0, kYellow = 1, kSkyBlue = 2 };
inline constexpr int kNumColours = 3;
const char* to_string(Colour c) noexcept;

// A post: one of a goal's, on the left or right of its mouth as seen from the pitch (the
// left post of the goal at +x is at +y, of the one at -x at -y); named by its goal's colour.
enum class LandmarkKind : int8_t { kBeacon = 0, kGoal = 1, kPostLeft = 2, kPostRight = 3 };
constexpr bool is_post(LandmarkKind k) noexcept {
  return k == LandmarkKind::kPostLeft || k == LandmarkKind::kPostRight;
}

struct Landmark {
  LandmarkKind kind = LandmarkKind::kBeacon;
  Colour top = Colour::kPink, bottom = Colour::kPink;  // a goal or a post: both the goal's colour
  double x_m = 0, y_m = 0;
  // The size vision measures it by: a beacon's two coloured bands' height, a goal's width, a
  // post's height.
  double size_m = 0;
  friend bool operator==(const Landmark&, const Landmark&) = default;
};

/// A straight white line of the pitch, along its middle, m.
struct FieldLine {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  friend bool operator==(const FieldLine&, const FieldLine&) = default;
};

/// The distance from (x, y) to the segment (x0, y0) - (x1, y1), m.
double distance_to_segment(double x, double y, double x0, double y0, double x1, double y1) noexcept;

struct FieldMap {
  static constexpr int kMaxLandmarks = 14;  // 8 beacons, 2 goals and their 4 posts
  std::array<Landmark, kMaxLandmarks> landmarks{};
  int count = 0;
  double length_m = 5.4, width_m = 3.6;  // between the goal lines / the touch lines
  // The white lines vision reports points of: straight ones and the centre circle (radius
  // about the centre spot; 0: none).
  static constexpr int kMaxLines = 12;
  std::array<FieldLine, kMaxLines> lines{};
  int num_lines = 0;
  double circle_radius_m = 0;
  friend bool operator==(const FieldMap&, const FieldMap&) = default;

  /// The league's markings at this map's size: both goal lines and touch lines, the halfway
  /// line, the centre circle, and a penalty area before each goal (depth from the goal line,
  /// width across). Replaces any lines there were.
  void set_markings(double penalty_depth_m, double penalty_width_m,
                    double circle_radius_m) noexcept;
  /// How far (x, y) is from the nearest line's middle, m (the circle's included); a map
  /// without lines: a large number.
  double distance_to_line(double x_m, double y_m) const noexcept;

  /// The index of the landmark vision names so, or -1.
  int find(LandmarkKind kind, Colour top, Colour bottom) const noexcept;
  /// Adds one; false when the map is full.
  bool add(const Landmark& l) noexcept;
  /// Adds a goal's two posts, their axes at x_m (the goal line's x plus the posts' radius
  /// outward), `goal_width_m` apart about y = 0.
  void add_goal_posts(Colour goal, double x_m, double goal_width_m, double height_m) noexcept;

  /// The legged2005 pitch (5.4 x 3.6 m): four beacons 1350 mm either side of the halfway
  /// line on the carpet's edge (y = +-1950 mm), the sky-blue goal the opponent's at +x and
  /// the yellow one at -x. Looking from the yellow goal to the sky-blue one, the beacons on
  /// the right (-y) are pink over the nearer goal's colour, those on the left the goal's
  /// colour over pink.
  /// Its lines: penalty areas 650 mm deep and 1300 mm wide, a centre circle of 180 mm.
  static FieldMap legged2005() noexcept;
  /// legged2004 (4.2 x 2.7 m): the same arrangement at its size (beacons at x = +-1050 mm,
  /// y = +-1500 mm), 0.6 m goals, penalty areas 450 x 1000 mm.
  static FieldMap legged2004() noexcept;
};

}  // namespace quadfuzz::localisation
