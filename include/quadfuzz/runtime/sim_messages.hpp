// The simulator's side of the messages: what the simulated robot's sensors publish
// (vision_t, joint_state_t) and the ground truth (truth_t), built from the sim's structs,
// and a publisher that writes messages to an LCM log and/or a bus. Host side.
#pragma once

#include <lcm/lcm.h>

#include <quadfuzz/joint_state_t.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <quadfuzz/truth_t.hpp>
#include <quadfuzz/vision_t.hpp>
#include <string>
#include <vector>

#include "quadfuzz/behaviors/perception.hpp"
#include "quadfuzz/sim/camera.hpp"
#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::runtime {

/// A camera reading as the controller receives it: the frame number and the head's angles
/// at the exposure added. The one conversion: vision_message() is its image on the wire,
/// and the learners' step-model environment hands it to the controller directly.
behaviors::VisionFrame vision_frame(const sim::VisionReading& v, const behaviors::HeadAngles& head,
                                    int64_t frame) noexcept;
/// The head's measured angles in a joint state.
behaviors::HeadAngles head_angles(const sim::JointState& js) noexcept;
vision_t vision_message(const sim::VisionReading& v, const sim::JointState& js, int64_t frame);
/// One exposure of the world's camera now (noise drawn from `camera`), as vision_t.
vision_t capture_vision(sim::Camera& camera, const sim::World& world, int64_t frame);
joint_state_t joint_state_message(int64_t utime, const sim::JointState& js);
truth_t truth_message(const sim::Truth& t);
/// truth_t goes out about every 10 ms: every lround(10 ms / step) physics steps, at least
/// every step (the shipped 8 ms step: every step, 125 Hz; 1 ms: 100 Hz). Publish when
/// `k % truth_every_steps(step_s) == 0`.
int truth_every_steps(double step_s);

/// Publishes every message into an LCM log (LCM's file provider; lcm-logplayer replays it)
/// and onto a bus, either optional. Throws std::runtime_error naming the log if it cannot
/// be opened for writing.
class LogPublisher {
 public:
  LogPublisher(const std::string& log_path, lcm_t* bus);
  ~LogPublisher();
  LogPublisher(const LogPublisher&) = delete;
  LogPublisher& operator=(const LogPublisher&) = delete;
  template <class Msg>
  void publish(const char* channel, const Msg& m) {
    if (!log_ && !bus_) return;
    const int n = msg::encode(m, buf_);
    if (n <= 0) return;
    if (log_) lcm_publish(log_, channel, buf_.data(), static_cast<unsigned>(n));
    if (bus_) lcm_publish(bus_, channel, buf_.data(), static_cast<unsigned>(n));
  }

 private:
  lcm_t* log_ = nullptr;
  lcm_t* bus_;
  std::vector<unsigned char> buf_;
};

}  // namespace quadfuzz::runtime
