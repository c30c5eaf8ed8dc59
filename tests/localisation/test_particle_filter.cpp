// The particle filter on a synthetic pitch: readings made from a true pose with the map's
// own geometry, noise from a stream of the test's. The filter must find the pose from
// nothing, follow a walk by odometry and readings, find itself again after a kidnap, skip
// what it cannot use, and never allocate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/localisation/particle_filter.hpp"

namespace quadfuzz::localisation {
namespace {

struct Pose {
  double x, y, h;
};

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// What a head sweeping +-90 deg sees at sweep phase `pan`: the landmarks within 28 deg of
// the camera's axis, bearing sigma 0.02 rad, range sigma 10 %.
std::vector<Observation> look(const FieldMap& m, const Pose& p, double pan, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  std::vector<Observation> v;
  for (int i = 0; i < m.count; ++i) {
    const Landmark& l = m.landmarks[static_cast<size_t>(i)];
    const double b = wrap(std::atan2(l.y_m - p.y, l.x_m - p.x) - p.h);
    if (std::fabs(wrap(b - pan)) > 28 * M_PI / 180) continue;
    const double r = std::hypot(l.x_m - p.x, l.y_m - p.y);
    v.push_back(
        {i, static_cast<float>(b + 0.02 * n(rng)), static_cast<float>(r * (1 + 0.1 * n(rng)))});
  }
  return v;
}

double pan_at(int frame) {  // a triangle wave, +-90 deg, 2 s a sweep at 30 frames/s
  const double t = std::fmod(frame / 60.0, 2.0);
  return (t < 1 ? -1 + 2 * t : 3 - 2 * t) * M_PI / 2;
}

double position_error(const PoseEstimate& e, const Pose& p) {
  return std::hypot(e.x_m - p.x, e.y_m - p.y);
}

TEST(ParticleFilter, FindsThePoseFromNothingAndFollowsAWalk) {
  const FieldMap m = FieldMap::legged2005();
  ParticleFilter f(m, FilterParams{});
  std::mt19937 rng(7);
  Pose truth{-1.2, 0.6, 0.4};
  std::vector<double> errors, heading_errors;
  for (int frame = 0; frame < 600; ++frame) {     // 20 s: walking forward, turning slowly
    const double dx = 0.1 / 30, dth = 0.15 / 30;  // 100 mm/s, 8.6 deg/s
    truth.x += std::cos(truth.h + dth / 2) * dx;
    truth.y += std::sin(truth.h + dth / 2) * dx;
    truth.h = wrap(truth.h + dth);
    // The odometry is 10 % long: the readings must correct it.
    f.predict(static_cast<float>(dx * 1.1), 0, static_cast<float>(dth));
    const auto obs = look(m, truth, pan_at(frame), rng);
    f.update(obs.data(), static_cast<int>(obs.size()));
    if (frame >= 150) {  // after 5 s
      errors.push_back(position_error(f.estimate(), truth));
      heading_errors.push_back(std::fabs(wrap(f.estimate().heading_rad - truth.h)));
    }
  }
  std::sort(errors.begin(), errors.end());
  std::sort(heading_errors.begin(), heading_errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.10);  // median, m
  EXPECT_LT(errors[errors.size() * 95 / 100], 0.25);
  EXPECT_LT(heading_errors[heading_errors.size() / 2], 5 * M_PI / 180);
  EXPECT_LT(f.estimate().sigma_m, 0.3f);
}

// A filter with its own seed.
ParticleFilter seeded(const FieldMap& m, uint64_t seed) {
  FilterParams fp;
  fp.seed = seed;
  return ParticleFilter(m, fp);
}

// 10 s standing at `truth` with the head sweeping: the filter finds the pose.
void stand(ParticleFilter& f, const FieldMap& m, const Pose& truth, std::mt19937& rng) {
  for (int frame = 0; frame < 300; ++frame) {
    const auto obs = look(m, truth, pan_at(frame), rng);
    f.predict(0, 0, 0);
    f.update(obs.data(), static_cast<int>(obs.size()));
  }
}

// Found: within 0.3 m and 15 deg.
bool found(const ParticleFilter& f, const Pose& truth) {
  return position_error(f.estimate(), truth) < 0.3 &&
         std::fabs(wrap(f.estimate().heading_rad - truth.h)) < 15 * M_PI / 180;
}

TEST(ParticleFilter, FindsItselfAgainAfterAKidnap) {
  const FieldMap m = FieldMap::legged2005();
  int recovered = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    ParticleFilter f = seeded(m, seed);
    std::mt19937 rng(static_cast<unsigned>(seed));
    Pose truth{1.0, -0.5, 2.5};
    stand(f, m, truth, rng);
    ASSERT_LT(position_error(f.estimate(), truth), 0.2) << seed;
    truth = {-1.5, 1.0, -1.0};  // carried to the other half, told nothing
    const int64_t resets_before = f.reset_particles();
    int frame = 300;
    for (; frame < 300 + 300; ++frame) {  // 10 s
      const auto obs = look(m, truth, pan_at(frame), rng);
      f.predict(0, 0, 0);
      f.update(obs.data(), static_cast<int>(obs.size()));
      if (found(f, truth)) break;
    }
    if (frame < 600) ++recovered;
    EXPECT_GT(f.reset_particles(), resets_before) << seed;  // found again by resetting
  }
  EXPECT_GE(recovered, 9);
}

// Carried to before the opponent goal, facing it: only the goal and its two posts in view
// (the beacons behind). The two posts' ranges seed the resets (one pose on the pitch fits
// both), and the filter finds itself; with the posts' ranges not given (bearings only)
// nothing seeds a reset and it does not.
TEST(ParticleFilter, FindsItselfBeforeTheGoalFromItsTwoPosts) {
  const FieldMap m = FieldMap::legged2005();
  for (const bool ranged : {true, false}) {
    int recovered = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      ParticleFilter f = seeded(m, seed);
      std::mt19937 rng(static_cast<unsigned>(seed));
      Pose truth{-1.0, 0.5, 0.0};
      stand(f, m, truth, rng);
      ASSERT_LT(position_error(f.estimate(), truth), 0.2) << seed;
      truth = {1.8, 0.0, 0.0};  // the goal ahead, its posts at +-23.5 deg
      int frame = 0;
      for (; frame < 300; ++frame) {  // 10 s, the head still
        auto obs = look(m, truth, 0.0, rng);
        for (Observation& o : obs)
          if (!is_post(m.landmarks[static_cast<size_t>(o.landmark)].kind))
            o.range_m = 0;  // the goal: its bearing only, as the robot's localiser gives it
          else if (!ranged)
            o.range_m = 0;
        f.predict(0, 0, 0);
        f.update(obs.data(), static_cast<int>(obs.size()));
        if (found(f, truth)) break;
      }
      if (frame < 300) ++recovered;
    }
    if (ranged)
      EXPECT_GE(recovered, 9);
    else
      EXPECT_LE(recovered, 1);
  }
}

// The white lines' points a robot at `p` sees in a ring of rays ahead (+-40 deg, out to
// 1.2 m): where each ray first crosses a line, found by marching along it, with 2 cm of
// noise along the ray. Body frame.
std::vector<LinePoint> line_points(const FieldMap& m, const Pose& p, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  std::vector<LinePoint> v;
  for (int k = 0; k < 6; ++k) {
    const double b = (-40 + 16 * k) * M_PI / 180;
    for (double r = 0.1; r < 1.2; r += 0.005) {
      const double x = p.x + r * std::cos(p.h + b), y = p.y + r * std::sin(p.h + b);
      if (m.distance_to_line(x, y) < 0.005) {
        const double rr = r + 0.02 * n(rng);
        v.push_back({static_cast<float>(rr * std::cos(b)), static_cast<float>(rr * std::sin(b))});
        break;
      }
    }
  }
  return v;
}

// Near the halfway line with the head down, a landmark only every second: the lines'
// points keep the pose closer than the odometry between the landmarks does (same
// readings, same seeds; the odometry 10 % long and turning 2 deg/s too little).
TEST(ParticleFilter, LinePointsSharpenThePoseBetweenLandmarks) {
  const FieldMap m = FieldMap::legged2005();
  auto run = [&](bool lines) {
    std::vector<double> errors;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      FilterParams fp;
      fp.seed = seed;
      fp.range_sigma_rel = 0.12f;  // look()'s ranges are 10 % off (the shipped 0.06: the camera's)
      ParticleFilter f(m, fp);
      f.reset_to(-0.6f, -0.4f, 0.3f, 0.05f, 0.05f);
      std::mt19937 rng(static_cast<unsigned>(seed));
      Pose truth{-0.6, -0.4, 0.3};
      for (int frame = 0; frame < 450; ++frame) {  // 15 s, 80 mm/s, turning 6 deg/s
        const double dx = 0.08 / 30, dth = 0.1 / 30;
        truth.x += std::cos(truth.h + dth / 2) * dx;
        truth.y += std::sin(truth.h + dth / 2) * dx;
        truth.h = wrap(truth.h + dth);
        f.predict(static_cast<float>(dx * 1.1), 0, static_cast<float>(dth - 0.035 / 30));
        const auto obs = frame % 30 == 0 ? look(m, truth, 0, rng) : std::vector<Observation>{};
        const auto pts = line_points(m, truth, rng);
        f.update(obs.data(), static_cast<int>(obs.size()), lines ? pts.data() : nullptr,
                 lines ? static_cast<int>(pts.size()) : 0);
        if (frame >= 60) errors.push_back(position_error(f.estimate(), truth));
      }
    }
    std::sort(errors.begin(), errors.end());
    return errors[errors.size() / 2];
  };
  const double with = run(true), without = run(false);
  EXPECT_LT(with, 0.6 * without) << with << " against " << without;
  EXPECT_LT(with, 0.05);
}

// The distance table is the map's distance to the nearest line, to within half a cell's
// diagonal and its 1 cm rounding; off: no table, and line points change nothing.
TEST(ParticleFilter, TheLineTableIsTheMapsDistance) {
  const FieldMap m = FieldMap::legged2005();
  ParticleFilter f(m, FilterParams{});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-3.6, 3.6), uy(-2.7, 2.7);
  for (int i = 0; i < 2000; ++i) {
    const double x = ux(rng), y = uy(rng);
    const double want = std::min(2.55, m.distance_to_line(x, y));
    EXPECT_NEAR(f.line_distance(static_cast<float>(x), static_cast<float>(y)), want,
                0.05 * M_SQRT1_2 + 0.006)
        << x << ", " << y;
  }
  FilterParams off;
  off.lines = false;
  ParticleFilter g(m, off);
  EXPECT_GT(g.line_distance(0, 0), 100.0f);
  g.reset_to(0.5f, 0.5f, 0, 0.05f, 0.05f);
  const LinePoint pts[] = {{0.3f, 0}, {0.4f, 0.1f}, {0.5f, -0.1f}};
  EXPECT_EQ(g.update(nullptr, 0, pts, 3), 0);
}

TEST(ParticleFilter, SkipsReadingsItCannotUseAndNeverAllocates) {
  const FieldMap m = FieldMap::legged2005();
  ParticleFilter f(m, FilterParams{});
  f.reset_to(0.5f, 0.5f, 0, 0.05f, 0.05f);
  const PoseEstimate before = f.estimate();
  const Observation bad[] = {{-1, 0.1f, 1}, {m.count, 0.1f, 1}, {0, NAN, 1}, {1, 0.2f, INFINITY}};
  test::AllocCounter::start();
  EXPECT_EQ(f.update(bad, 4), 0);
  f.predict(NAN, 0, 0);                                         // a non-finite motion is no motion
  const Observation good[] = {{0, 0.3f, 2.0f}, {4, -0.2f, 0}};  // the goal: bearing only
  EXPECT_EQ(f.update(good, 2), 2);
  // Line points, on a filter told where it is: the non-finite one skipped, a lone one
  // unused (a false detection mostly comes alone), three used.
  ParticleFilter g(m, FilterParams{});
  g.reset_to(0.5f, 0.5f, 0, 0.05f, 0.05f);
  const LinePoint one[] = {{0.4f, NAN}, {0.5f, 0.1f}};
  EXPECT_EQ(g.update(nullptr, 0, one, 2), 0);
  const LinePoint three[] = {{0.4f, 0}, {0.5f, 0.1f}, {0.6f, -0.1f}};
  EXPECT_EQ(g.update(nullptr, 0, three, 3), 3);
  // Lost by the landmarks (the readings fit nowhere near), the lines are not used.
  const Observation wrong[] = {{0, 0.3f, 2.0f}};
  g.update(wrong, 1);
  EXPECT_EQ(g.update(nullptr, 0, three, 3), 0);
  EXPECT_EQ(test::AllocCounter::stop(), 0u);
  EXPECT_EQ(f.estimate().x_m == before.x_m, false);  // resampled after the good readings
  EXPECT_TRUE(std::isfinite(f.estimate().x_m));
}

TEST(ParticleFilter, TheSameSeedGivesTheSameEstimate) {
  const FieldMap m = FieldMap::legged2005();
  auto run = [&](uint64_t seed) {
    FilterParams fp;
    fp.seed = seed;
    ParticleFilter f(m, fp);
    std::mt19937 rng(3);
    for (int frame = 0; frame < 60; ++frame) {
      const auto obs = look(m, {0.2, -0.3, 1.0}, pan_at(frame), rng);
      f.predict(0.002f, 0, 0.001f);
      f.update(obs.data(), static_cast<int>(obs.size()));
    }
    return f.estimate();
  };
  const PoseEstimate a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_NE(a.x_m, c.x_m);
}

TEST(FieldMap, NamesEachLandmarkOnceAndTheLeaguePitchesAreSymmetric) {
  for (const FieldMap& m : {FieldMap::legged2005(), FieldMap::legged2004()}) {
    ASSERT_EQ(m.count, 10);  // four beacons, two goals, four posts
    for (int i = 0; i < m.count; ++i) {
      const Landmark& l = m.landmarks[static_cast<size_t>(i)];
      EXPECT_EQ(m.find(l.kind, l.top, l.bottom), i);
      // On the pitch or, a post, its radius behind a goal line.
      EXPECT_LE(std::fabs(l.x_m), m.length_m / 2 + 0.02 + 1e-9);
      if (is_post(l.kind)) {
        // Left as seen from the pitch: the goal at +x has it at +y, the one at -x at -y.
        const bool left = l.kind == LandmarkKind::kPostLeft;
        EXPECT_GT(l.x_m * l.y_m * (left ? 1 : -1), 0) << i;
        const int goal = m.find(LandmarkKind::kGoal, l.top, l.top);  // its goal's end
        ASSERT_GE(goal, 0) << i;
        EXPECT_GT(m.landmarks[static_cast<size_t>(goal)].x_m * l.x_m, 0) << i;
      }
    }
    EXPECT_EQ(m.find(LandmarkKind::kBeacon, Colour::kPink, Colour::kPink), -1);
  }
  // The lines: on each the distance is 0; elsewhere that to the nearest of the circle, the
  // penalty area's front and the touch line.
  const FieldMap l = FieldMap::legged2005();
  EXPECT_EQ(l.num_lines, 11);
  for (int i = 0; i < l.num_lines; ++i) {
    const FieldLine& s = l.lines[static_cast<size_t>(i)];
    EXPECT_NEAR(l.distance_to_line((s.x0 + s.x1) / 2, (s.y0 + s.y1) / 2), 0, 1e-12) << i;
  }
  EXPECT_NEAR(l.distance_to_line(0.1, 0), 0.08, 1e-12);    // the circle, nearer than x = 0
  EXPECT_NEAR(l.distance_to_line(1.0, 0), 0.82, 1e-12);    // the circle at 0.18
  EXPECT_NEAR(l.distance_to_line(1.4, 0.3), 0.65, 1e-12);  // the penalty area's front at 2.05
  EXPECT_NEAR(l.distance_to_line(1.0, 1.5), 0.3, 1e-12);   // the touch line at 1.8
  FieldMap none;
  EXPECT_GT(none.distance_to_line(0, 0), 100);
  FieldMap full;
  for (int i = 0; i < FieldMap::kMaxLandmarks; ++i)
    EXPECT_TRUE(full.add({}));
  EXPECT_FALSE(full.add({}));
}

}  // namespace
}  // namespace quadfuzz::localisation
