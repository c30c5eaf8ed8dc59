// The rectangular paw locus of one leg (Hu & Gu; rUNSWift's QuadWalk), written once for
// every leg. Over one cycle of phase u in [0, 1):
//   stance  u in [0, duty):  on the ground, a straight line from home - stroke/2 to
//                            home + stroke/2 at constant speed (stroke: paw displacement
//                            relative to the body over the stance; walking forward makes
//                            it point backward);
//   swing   u in [duty, 1):  lift straight up by the step height, move through the air to
//                            the next stance's start, lower straight down. The swing time is
//                            shared among lift, air and lower in proportion to their
//                            distances (vertical ones weighted 1.5: they load the knee);
//                            each segment eases in and out with a trapezoidal speed profile,
//                            so the swing starts and ends at rest.
// Positions are continuous everywhere. Velocities are the exact derivatives of the
// positions within each segment; at the four corners of the rectangle the velocity
// changes direction (it is a rectangle), from the stance speed to zero at lift-off and
// touch-down.
//
// The next stance's stroke may differ from the last one (a new command): the air segment
// ends where the next stance starts, so a change of command never makes the paw jump.
#pragma once

#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::gait {

struct LocusParams {
  Vec3 home = Vec3::Zero();    // paw's neutral point, body frame, m (z = -stance height)
  Vec3 stroke = Vec3::Zero();  // paw displacement over the stance, body frame, m (z = 0)
  double step_height_m = 0;    // lift above the ground during swing, m
  double duty = 0.5;           // share of the cycle on the ground, (0, 1)
};

struct PawState {
  Vec3 position = Vec3::Zero();  // body frame, m
  Vec3 velocity = Vec3::Zero();  // body frame, m per unit phase (divide by cycle time)
  bool on_ground = true;
};

/// The paw at phase u of a cycle whose stance uses `current` and whose swing leads from
/// the end of `current`'s stance to the start of `next`'s stance, lifting by
/// next.step_height_m (the swing belongs to the step being taken).
PawState paw_at(const LocusParams& current, const LocusParams& next, double u) noexcept;

}  // namespace quadfuzz::gait
