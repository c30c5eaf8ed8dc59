#include "quadfuzz/runtime/motion_node.hpp"

namespace quadfuzz::runtime {

std::vector<std::string> MotionConfig::validate() const {
  std::vector<std::string> e = gait::WalkEngine::check(model, gait);
  if (command_timeout_us <= 0) e.push_back("motion.command_timeout_us: expected > 0 us");
  return e;
}

MotionOutput MotionNode::step(const MotionInput& in) noexcept {
  if (in.command && gate_.take(in.command->seq, in.utime)) {
    // Freshness is judged by arrival (this tick's clock), not by the sender's clock.
    const gait::StepCommand code = in.command->command;
    if (gait::is_valid(code)) {
      command_ = code;
      ++counters_.commands;
    } else {
      command_ = gait::StepCommand::kStop;
      ++counters_.invalid;
    }
  }
  const SequenceCounts& sc = gate_.counts();
  counters_.lost = sc.lost;
  counters_.reordered = sc.reordered;
  counters_.restarts = sc.restarts;
  const bool have_command = gate_.any_taken();
  const bool stale = !have_command || in.utime - gate_.last_taken_us() > config_.command_timeout_us;
  if (stale && !watchdog_ && have_command) ++counters_.watchdog_trips;
  watchdog_ = stale;

  MotionOutput out;
  out.executing = stale ? gait::StepCommand::kStop : command_;
  out.watchdog_stopped = stale;
  gait::WalkInput wi;
  wi.command = out.executing;
  wi.head_rad = in.head_rad;
  out.walk = walk_.step(wi);
  return out;
}

}  // namespace quadfuzz::runtime
