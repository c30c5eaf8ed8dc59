// The particle filter on a synthetic pitch: readings made from a true pose with the map's
// own geometry, noise from a stream of the test's. The filter must find the pose from
// nothing, follow a walk by odometry and readings, find itself again after a kidnap, skip
// what it cannot use, and never allocate.
#include <gtest/gtest.h>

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

TEST(ParticleFilter, FindsItselfAgainAfterAKidnap) {
  const FieldMap m = FieldMap::legged2005();
  int recovered = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    FilterParams fp;
    fp.seed = seed;
    ParticleFilter f(m, fp);
    std::mt19937 rng(static_cast<unsigned>(seed));
    Pose truth{1.0, -0.5, 2.5};
    for (int frame = 0; frame < 300; ++frame) {  // 10 s standing: found
      const auto obs = look(m, truth, pan_at(frame), rng);
      f.predict(0, 0, 0);
      f.update(obs.data(), static_cast<int>(obs.size()));
    }
    ASSERT_LT(position_error(f.estimate(), truth), 0.2) << seed;
    truth = {-1.5, 1.0, -1.0};  // carried to the other half, told nothing
    const int64_t resets_before = f.reset_particles();
    int frame = 300;
    for (; frame < 300 + 300; ++frame) {  // 10 s
      const auto obs = look(m, truth, pan_at(frame), rng);
      f.predict(0, 0, 0);
      f.update(obs.data(), static_cast<int>(obs.size()));
      if (position_error(f.estimate(), truth) < 0.3 &&
          std::fabs(wrap(f.estimate().heading_rad - truth.h)) < 15 * M_PI / 180)
        break;
    }
    if (frame < 600) ++recovered;
    EXPECT_GT(f.reset_particles(), resets_before) << seed;  // found again by resetting
  }
  EXPECT_GE(recovered, 9);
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
    ASSERT_EQ(m.count, 6);
    for (int i = 0; i < m.count; ++i) {
      const Landmark& l = m.landmarks[static_cast<size_t>(i)];
      EXPECT_EQ(m.find(l.kind, l.top, l.bottom), i);
      EXPECT_LE(std::fabs(l.x_m), m.length_m / 2 + 1e-9);
    }
    EXPECT_EQ(m.find(LandmarkKind::kBeacon, Colour::kPink, Colour::kPink), -1);
  }
  FieldMap full;
  for (int i = 0; i < FieldMap::kMaxLandmarks; ++i)
    EXPECT_TRUE(full.add({}));
  EXPECT_FALSE(full.add({}));
}

}  // namespace
}  // namespace quadfuzz::localisation
