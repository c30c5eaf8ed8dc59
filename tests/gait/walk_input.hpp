// The walk engine's input for a one-step command alone (head straight ahead), for the gait
// tests.
#pragma once

#include "quadfuzz/gait/walk_engine.hpp"

namespace quadfuzz::gait::test {

inline WalkInput cmd(StepCommand c) {
  WalkInput in;
  in.command = c;
  return in;
}

}  // namespace quadfuzz::gait::test
