// The URDF reader (urdfdom and the project's checks): a robot description whose numbers
// ODE can take (finite, positive definite inertias, bounded offsets), or errors naming the
// source.
#include <cmath>

#include "fuzz_common.hpp"
#include "quadfuzz/sim/robot_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  const sim::RobotLoad r = sim::load_robot_from_string(fuzz::text(data, size), "fuzz.urdf");
  fuzz::require_load(r.robot.has_value(), r.errors, "fuzz.urdf");
  if (r.robot)
    for (const sim::LinkInfo& l : r.robot->links) {
      QF_FUZZ_REQUIRE(l.mass_kg > 0 && std::isfinite(l.mass_kg));
      QF_FUZZ_REQUIRE(l.inertia.allFinite());
    }
  return 0;
}
