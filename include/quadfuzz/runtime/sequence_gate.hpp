// A receiver's check of a message stream's sequence numbers (step_command_t in the motion
// node, joint_targets_t in the simulator node): a message is taken when its number is newer
// than the last one taken; loss (a gap) and reordering or duplication (an older or equal
// number, ignored) are counted. After a silence longer than the timeout -- nothing taken for
// that long -- any number starts a new stream: a restarted sender counts from 0 again, and
// a forged number far ahead locks the real stream out for one timeout at most.
// Arithmetic modulo 2^32 (C++20 makes the conversion back to int32 modular): wrap-safe for
// gaps below 2^31. noexcept, no heap.
#pragma once

#include <cstdint>

namespace quadfuzz::runtime {

struct SequenceCounts {
  uint32_t taken = 0;
  uint32_t lost = 0;       // sequence numbers skipped
  uint32_t reordered = 0;  // not newer than the last taken (late or repeated), ignored
  uint32_t restarts = 0;   // an older number after a silence: a new stream
};

class SequenceGate {
 public:
  explicit SequenceGate(int64_t timeout_us) noexcept : timeout_us_(timeout_us) {}

  /// Whether the message numbered `seq`, arriving at `now_us` (the receiver's clock), is taken.
  bool take(int32_t seq, int64_t now_us) noexcept {
    const bool silent = !have_ || now_us - last_taken_us_ > timeout_us_;
    const int32_t ahead =
        have_ ? static_cast<int32_t>(static_cast<uint32_t>(seq) - static_cast<uint32_t>(last_seq_))
              : 1;
    const bool restart = have_ && silent && ahead <= 0;
    if (ahead <= 0 && !restart) {
      ++counts_.reordered;
      return false;
    }
    if (restart) ++counts_.restarts;
    if (!restart && ahead > 1) counts_.lost += static_cast<uint32_t>(ahead - 1);
    ++counts_.taken;
    have_ = true;
    last_seq_ = seq;
    last_taken_us_ = now_us;
    return true;
  }
  /// When the last message was taken (valid once one was).
  int64_t last_taken_us() const noexcept { return last_taken_us_; }
  bool any_taken() const noexcept { return have_; }
  const SequenceCounts& counts() const noexcept { return counts_; }

 private:
  int64_t timeout_us_;
  bool have_ = false;
  int32_t last_seq_ = 0;
  int64_t last_taken_us_ = 0;
  SequenceCounts counts_;
};

}  // namespace quadfuzz::runtime
