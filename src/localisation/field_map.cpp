#include "quadfuzz/localisation/field_map.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::localisation {

const char* to_string(Colour c) noexcept {
  switch (c) {
    case Colour::kPink:
      return "pink";
    case Colour::kYellow:
      return "yellow";
    case Colour::kSkyBlue:
      return "skyblue";
  }
  return "?";
}

int FieldMap::find(LandmarkKind kind, Colour top, Colour bottom) const noexcept {
  for (int i = 0; i < count; ++i) {
    const Landmark& l = landmarks[static_cast<size_t>(i)];
    if (l.kind == kind && l.top == top && l.bottom == bottom) return i;
  }
  return -1;
}

bool FieldMap::add(const Landmark& l) noexcept {
  if (count >= kMaxLandmarks) return false;
  landmarks[static_cast<size_t>(count++)] = l;
  return true;
}

void FieldMap::set_markings(double penalty_depth_m, double penalty_width_m,
                            double circle_radius) noexcept {
  const double hx = length_m / 2, hy = width_m / 2, px = hx - penalty_depth_m,
               py = penalty_width_m / 2;
  const FieldLine all[] = {{hx, -hy, hx, hy},   {-hx, -hy, -hx, hy}, {-hx, hy, hx, hy},
                           {-hx, -hy, hx, -hy}, {0, -hy, 0, hy},     {px, -py, px, py},
                           {px, py, hx, py},    {px, -py, hx, -py},  {-px, -py, -px, py},
                           {-px, py, -hx, py},  {-px, -py, -hx, -py}};
  num_lines = 0;
  for (const FieldLine& l : all)
    lines[static_cast<size_t>(num_lines++)] = l;
  circle_radius_m = circle_radius;
}

double distance_to_segment(double x, double y, double x0, double y0, double x1,
                           double y1) noexcept {
  const double ux = x1 - x0, uy = y1 - y0, len2 = ux * ux + uy * uy;
  const double t = len2 > 0 ? std::clamp(((x - x0) * ux + (y - y0) * uy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - x0 - t * ux, y - y0 - t * uy);
}

double FieldMap::distance_to_line(double x, double y) const noexcept {
  double best = circle_radius_m > 0 ? std::fabs(std::hypot(x, y) - circle_radius_m) : 1e9;
  for (int i = 0; i < num_lines; ++i) {
    const FieldLine& l = lines[static_cast<size_t>(i)];
    best = std::min(best, distance_to_segment(x, y, l.x0, l.y0, l.x1, l.y1));
  }
  return best;
}

void FieldMap::add_goal_posts(Colour goal, double x_m, double goal_width_m,
                              double height_m) noexcept {
  const double left_y = (x_m > 0 ? 1 : -1) * goal_width_m / 2;  // left as seen from the pitch
  add({LandmarkKind::kPostLeft, goal, goal, x_m, left_y, height_m});
  add({LandmarkKind::kPostRight, goal, goal, x_m, -left_y, height_m});
}

namespace {

FieldMap league_pitch(double length_m, double width_m, double beacon_x_m, double beacon_y_m,
                      double goal_width_m) {
  constexpr double kBands = 0.2;  // two coloured bands of 100 mm
  // The posts: 20 mm in radius, their axes just behind the goal line; 300 mm high.
  constexpr double kPostRadius = 0.02, kGoalHeight = 0.3;
  FieldMap m;
  m.length_m = length_m;
  m.width_m = width_m;
  const Colour pink = Colour::kPink, blue = Colour::kSkyBlue, yellow = Colour::kYellow;
  m.add({LandmarkKind::kBeacon, pink, blue, beacon_x_m, -beacon_y_m, kBands});
  m.add({LandmarkKind::kBeacon, pink, yellow, -beacon_x_m, -beacon_y_m, kBands});
  m.add({LandmarkKind::kBeacon, blue, pink, beacon_x_m, beacon_y_m, kBands});
  m.add({LandmarkKind::kBeacon, yellow, pink, -beacon_x_m, beacon_y_m, kBands});
  m.add({LandmarkKind::kGoal, blue, blue, length_m / 2, 0, goal_width_m});
  m.add({LandmarkKind::kGoal, yellow, yellow, -length_m / 2, 0, goal_width_m});
  m.add_goal_posts(blue, length_m / 2 + kPostRadius, goal_width_m, kGoalHeight);
  m.add_goal_posts(yellow, -length_m / 2 - kPostRadius, goal_width_m, kGoalHeight);
  return m;
}

}  // namespace

FieldMap FieldMap::legged2005() noexcept {
  FieldMap m = league_pitch(5.4, 3.6, 1.35, 1.95, 0.8);
  m.set_markings(0.65, 1.3, 0.18);
  return m;
}

FieldMap FieldMap::legged2004() noexcept {
  FieldMap m = league_pitch(4.2, 2.7, 1.05, 1.5, 0.6);
  m.set_markings(0.45, 1.0, 0.18);
  return m;
}

}  // namespace quadfuzz::localisation
