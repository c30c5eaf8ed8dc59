#include "quadfuzz/runtime/motion_node.hpp"

namespace quadfuzz::runtime {

std::vector<std::string> MotionConfig::validate() const {
  std::vector<std::string> e = gait::WalkEngine::check(model, gait);
  if (command_timeout_us <= 0) e.push_back("motion.command_timeout_us: expected > 0 us");
  return e;
}

MotionNode::MotionNode(const MotionConfig& config) noexcept
    : config_(config), walk_(config.model, config.gait) {}

MotionOutput MotionNode::step(const MotionInput& in) noexcept {
  const bool stale_before =
      !have_command_ || in.utime - last_command_utime_ > config_.command_timeout_us;
  if (in.command) {
    const StepCommandIn& c = *in.command;
    // Sequence arithmetic modulo 2^32 (C++20 makes the conversion back to int32 modular):
    // wrap-safe for gaps below 2^31.
    const int32_t ahead =
        last_seq_
            ? static_cast<int32_t>(static_cast<uint32_t>(c.seq) - static_cast<uint32_t>(*last_seq_))
            : 1;
    // After a silence longer than the timeout, any sequence number starts a new stream (the
    // sender may have restarted from 0).
    const bool restart = last_seq_ && stale_before && ahead <= 0;
    if (ahead <= 0 && !restart) {
      ++counters_.reordered;
    } else {
      if (restart) ++counters_.restarts;
      if (!restart && ahead > 1) counters_.lost += static_cast<uint32_t>(ahead - 1);
      last_seq_ = c.seq;
      const gait::StepCommand code = c.command;
      if (gait::is_valid(code)) {
        command_ = code;
        ++counters_.commands;
      } else {
        command_ = gait::StepCommand::kStop;
        ++counters_.invalid;
      }
      // Freshness is judged by arrival (this tick's clock), not by the sender's clock.
      last_command_utime_ = in.utime;
      have_command_ = true;
    }
  }
  const bool stale = !have_command_ || in.utime - last_command_utime_ > config_.command_timeout_us;
  if (stale && !watchdog_ && have_command_) ++counters_.watchdog_trips;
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
