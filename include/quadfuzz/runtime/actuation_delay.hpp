// The one-step actuation delay between a decision and its execution (Hu & Gu's simulator:
// the robot executes a command one step after deciding it). The single place the delay is
// applied: every runner passes its decisions through one of these. Fixed storage, no heap.
#pragma once

#include <array>
#include <cstdint>

#include "quadfuzz/core/check.hpp"
#include "quadfuzz/gait/types.hpp"

namespace quadfuzz::runtime {

class ActuationDelay {
 public:
  static constexpr int kMaxSteps = 8;
  /// steps: decisions of delay, clamped to [0, kMaxSteps]. Before the first decisions have
  /// come through, the robot executes STOP.
  explicit ActuationDelay(int steps) noexcept
      : steps_(steps < 0 ? 0 : (steps > kMaxSteps ? kMaxSteps : steps)) {
    queue_.fill(gait::StepCommand::kStop);
  }
  /// Takes this step's decision; returns the command to execute this step.
  gait::StepCommand push(gait::StepCommand decided) noexcept {
    if (steps_ == 0) return decided;
    QF_ASSERT(head_ >= 0 && head_ < steps_);
    const gait::StepCommand due = queue_[static_cast<size_t>(head_)];
    queue_[static_cast<size_t>(head_)] = decided;
    head_ = (head_ + 1) % steps_;
    return due;
  }
  int steps() const noexcept { return steps_; }
  /// The command push() will return `i` pushes from now (0 .. steps() - 1): the decisions
  /// still to execute, the next first.
  gait::StepCommand due(int i) const noexcept {
    QF_ASSERT(i >= 0 && i < steps_);
    return queue_[static_cast<size_t>((head_ + i) % steps_)];
  }

 private:
  int steps_;
  int head_ = 0;
  std::array<gait::StepCommand, kMaxSteps> queue_{};
};

}  // namespace quadfuzz::runtime
