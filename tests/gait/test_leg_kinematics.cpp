// Leg IK/FK: IK o FK is the identity over a dense grid of reachable targets (below 1 um),
// results respect the joint limits, unreachable targets are reported, never a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "quadfuzz/gait/leg_kinematics.hpp"

namespace quadfuzz::gait {
namespace {

class LegKinematicsTest : public ::testing::TestWithParam<Leg> {};

TEST_P(LegKinematicsTest, InverseOfForwardIsIdentityOverDenseGrid) {
  const RobotModel model;
  const LegKinematics kin(model, GetParam());
  const JointLimit l1 = model.limit(joint_index(GetParam(), 0));
  const JointLimit l3 = model.limit(joint_index(GetParam(), 2));
  int n = 0;
  double worst = 0;
  const JointLimit l2 = model.limit(joint_index(GetParam(), 1));
  // The grid includes every limit (the last step lands on the upper limit).
  auto grid = [](const JointLimit& l, double step) {
    std::vector<double> v;
    for (double q = l.min_rad; q < l.max_rad; q += step)
      v.push_back(q);
    v.push_back(l.max_rad);
    return v;
  };
  for (double q1 : grid(l1, deg(4))) {
    for (double q2 : grid(l2, deg(4))) {
      for (double q3 : grid(l3, deg(4))) {
        const LegAngles q = {q1, q2, q3};
        const Vec3 p = kin.forward(q);
        const IkResult r = kin.inverse(p);
        ASSERT_TRUE(r.ok()) << to_string(r.status) << " at q = " << q1 << ", " << q2 << ", " << q3;
        const double err = (kin.forward(r.q) - p).norm();
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-6) << "q = " << q1 << ", " << q2 << ", " << q3;
        ++n;
      }
    }
  }
  EXPECT_GT(n, 20000);
  EXPECT_LT(worst, 1e-9);  // closed form: far below the 1 um requirement
}

TEST_P(LegKinematicsTest, UnreachableTargetsAreReported) {
  const RobotModel model;
  const LegKinematics kin(model, GetParam());
  const Vec3 shoulder = model.shoulder(GetParam());
  const double out = is_left(GetParam()) ? 1.0 : -1.0;
  IkResult r = kin.inverse(shoulder + Vec3(0, 0, -0.5));  // far below reach
  EXPECT_EQ(r.status, IkStatus::kTooFar);
  r = kin.inverse(shoulder + Vec3(0, 0, -0.001));  // inside the leg: too close
  EXPECT_EQ(r.status, IkStatus::kTooFar);
  r = kin.inverse(shoulder + Vec3(0, -out * 0.12, -0.05));  // far inward: J2 would be < -15
  EXPECT_FALSE(r.ok());
  r = kin.inverse(shoulder + Vec3(0, 0, 0.13));  // straight up: J1 would be 180 deg
  EXPECT_EQ(r.status, IkStatus::kJointLimits);
  r = kin.inverse(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_EQ(r.status, IkStatus::kNotFinite);
  r = kin.inverse(Vec3(0, std::numeric_limits<double>::infinity(), 0));
  EXPECT_EQ(r.status, IkStatus::kNotFinite);
}

std::string leg_name(const ::testing::TestParamInfo<Leg>& info) {
  static const char* const kNames[] = {"LeftFront", "RightFront", "LeftHind", "RightHind"};
  return kNames[index(info.param)];
}
INSTANTIATE_TEST_SUITE_P(AllLegs, LegKinematicsTest,
                         ::testing::Values(Leg::kLeftFront, Leg::kRightFront, Leg::kLeftHind,
                                           Leg::kRightHind),
                         leg_name);

// Sign conventions (robot_model.hpp): positive J1 swings the paw forward for every leg,
// positive J2 outward, positive J3 folds front knees backward and hind knees forward.
TEST(LegKinematics, SignConventions) {
  const RobotModel model;
  for (Leg l : kAllLegs) {
    const LegKinematics kin(model, l);
    const Vec3 zero = kin.forward({0, 0, 0});
    const Vec3 fwd = kin.forward({deg(10), 0, 0});
    const Vec3 outward = kin.forward({0, deg(10), 0});
    const Vec3 knee = kin.forward({0, 0, deg(30)});
    EXPECT_GT(fwd.x(), zero.x()) << index(l);
    EXPECT_GT((outward.y() - zero.y()) * (is_left(l) ? 1 : -1), 0) << index(l);
    EXPECT_GT((knee.x() - zero.x()) * (is_front(l) ? -1 : 1), 0) << index(l);
    // Straight leg: below the shoulder by upper + lower, offset by the knee offset.
    const LegGeometry& g = model.leg(l);
    EXPECT_NEAR(zero.z(), -(g.upper_m + g.lower_m), 1e-12);
    EXPECT_NEAR(std::fabs(zero.x() - model.shoulder(l).x()), g.knee_offset_m, 1e-12);
  }
  EXPECT_EQ(model.limit(joint_index(Leg::kLeftHind, 0)).min_rad, deg(-135));
  EXPECT_EQ(model.limit(joint_index(Leg::kLeftHind, 0)).max_rad, deg(120));
  EXPECT_EQ(model.limit(joint_index(Leg::kRightFront, 0)).max_rad, deg(135));
}

}  // namespace
}  // namespace quadfuzz::gait
