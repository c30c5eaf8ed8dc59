#include "quadfuzz/localisation/field_map.hpp"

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

namespace {

FieldMap league_pitch(double length_m, double width_m, double beacon_x_m, double beacon_y_m,
                      double goal_width_m) {
  constexpr double kBands = 0.2;  // two coloured bands of 100 mm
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
  return m;
}

}  // namespace

FieldMap FieldMap::legged2005() noexcept {
  return league_pitch(5.4, 3.6, 1.35, 1.95, 0.8);
}

FieldMap FieldMap::legged2004() noexcept {
  return league_pitch(4.2, 2.7, 1.05, 1.5, 0.6);
}

}  // namespace quadfuzz::localisation
