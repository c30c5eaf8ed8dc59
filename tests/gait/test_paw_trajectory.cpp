// The rectangular locus: straight constant-speed stance at constant height, swing clearing
// the ground by the step height, continuity at every phase boundary, velocities that are the
// derivatives of the positions.
#include <gtest/gtest.h>

#include "quadfuzz/gait/paw_trajectory.hpp"

namespace quadfuzz::gait {
namespace {

LocusParams params(Vec3 stroke, double h = 0.02, double duty = 0.6) {
  LocusParams p;
  p.home = Vec3(0.065, 0.075, -0.105);
  p.stroke = stroke;
  p.step_height_m = h;
  p.duty = duty;
  return p;
}

TEST(PawTrajectory, StanceIsStraightAtConstantSpeedAndHeight) {
  const LocusParams p = params(Vec3(-0.06, 0.01, 0));
  const double du = 1e-3;
  for (double u = 0; u + du < p.duty; u += du) {
    const PawState a = paw_at(p, p, u), b = paw_at(p, p, u + du);
    ASSERT_TRUE(a.on_ground);
    EXPECT_NEAR(a.position.z(), p.home.z(), 1e-15);
    // Equal displacement per equal phase step, along the stroke.
    EXPECT_NEAR(((b.position - a.position) - p.stroke * (du / p.duty)).norm(), 0, 1e-12);
    EXPECT_NEAR((a.velocity - p.stroke / p.duty).norm(), 0, 1e-12);
  }
  EXPECT_NEAR((paw_at(p, p, 0).position - (p.home - p.stroke / 2)).norm(), 0, 1e-15);
}

TEST(PawTrajectory, SwingClearsTheGroundByTheStepHeight) {
  const LocusParams p = params(Vec3(-0.06, 0, 0), 0.02);
  double top = -1;
  for (double u = p.duty; u < 1; u += 1e-4) {
    const PawState s = paw_at(p, p, u);
    EXPECT_FALSE(s.on_ground);
    EXPECT_GE(s.position.z(), p.home.z() - 1e-15);
    top = std::max(top, s.position.z());
  }
  EXPECT_NEAR(top - p.home.z(), 0.02, 1e-9);
}

TEST(PawTrajectory, ContinuousAtEveryPhaseBoundaryIncludingANewStroke) {
  const LocusParams cur = params(Vec3(-0.06, 0.01, 0), 0.02, 0.5);
  LocusParams next = params(Vec3(0.03, -0.02, 0), 0.02, 0.5);  // the command changed
  const double h = 0.02, air = ((next.home - next.stroke / 2) - (cur.home + cur.stroke / 2)).norm();
  const double w = 1.5;  // the weight of vertical moves (paw_trajectory.cpp)
  const double total = 2 * w * h + air, swing = 1 - cur.duty;
  const double boundaries[] = {cur.duty, cur.duty + swing * w * h / total,
                               cur.duty + swing * (w * h + air) / total};
  for (double b : boundaries) {
    const double eps = 1e-9;
    const Vec3 before = paw_at(cur, next, b - eps).position;
    const Vec3 after = paw_at(cur, next, b + eps).position;
    EXPECT_LT((after - before).norm(), 1e-6) << "jump at u = " << b;
  }
  // The cycle's end meets the next stance's start.
  EXPECT_LT((paw_at(cur, next, 1 - 1e-12).position - paw_at(next, next, 0).position).norm(), 1e-9);
}

TEST(PawTrajectory, VelocityIsTheDerivativeOfPosition) {
  const LocusParams cur = params(Vec3(-0.05, 0.02, 0), 0.018, 0.55);
  const LocusParams next = params(Vec3(-0.03, 0.0, 0), 0.018, 0.55);
  const double du = 1e-6;
  for (double u = 0.003; u < 0.997; u += 0.0137) {
    const Vec3 fd =
        (paw_at(cur, next, u + du).position - paw_at(cur, next, u - du).position) / (2 * du);
    const Vec3 v = paw_at(cur, next, u).velocity;
    EXPECT_NEAR((fd - v).norm(), 0, 1e-5 * (1 + v.norm())) << "u = " << u;
  }
}

TEST(PawTrajectory, StandingStill) {
  const LocusParams p = params(Vec3::Zero(), 0.0);
  for (double u = 0; u < 1; u += 0.01)
    EXPECT_EQ(paw_at(p, p, u).position, p.home);
}

}  // namespace
}  // namespace quadfuzz::gait
