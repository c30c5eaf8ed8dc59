#include "quadfuzz/runtime/faults.hpp"

#include <string>

namespace quadfuzz::runtime {

FaultInjector::FaultInjector(const scenario::FaultSpec& spec, uint64_t world_seed)
    : spec_(spec), rng_(spec.seed != 0 ? spec.seed : world_seed ^ 0xFA017ull) {
  for (size_t k = 0; k < sim::kJointNames.size(); ++k)
    if (spec_.servo_joint == sim::kJointNames[k]) servo_joint_ = static_cast<int>(k);
}

bool FaultInjector::controller_silent(int64_t utime) {
  const double t = static_cast<double>(utime) * 1e-6;
  const bool silent = spec_.controller_silent_from_s >= 0 && spec_.controller_silent_s > 0 &&
                      t >= spec_.controller_silent_from_s &&
                      t < spec_.controller_silent_from_s + spec_.controller_silent_s;
  c_.silent_ticks += silent ? 1 : 0;
  return silent;
}

void FaultInjector::servo(sim::World& world, int64_t utime) {
  if (c_.servo_failed || servo_joint_ < 0 || spec_.servo == scenario::FaultSpec::Servo::kNone ||
      static_cast<double>(utime) * 1e-6 < spec_.servo_from_s)
    return;
  using F = sim::World::ServoFault;
  const F f = spec_.servo == scenario::FaultSpec::Servo::kWeak    ? F::kWeak
              : spec_.servo == scenario::FaultSpec::Servo::kStuck ? F::kStuck
                                                                  : F::kDead;
  world.set_servo_fault(servo_joint_, f, spec_.servo_strength);
  c_.servo_failed = true;
}

}  // namespace quadfuzz::runtime
