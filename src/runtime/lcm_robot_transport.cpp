#include "quadfuzz/runtime/lcm_robot_transport.hpp"

#include <poll.h>

#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

#include "quadfuzz/runtime/messages.hpp"

namespace quadfuzz::runtime {

LcmRobotTransport::LcmRobotTransport(const std::string& url) : lcm_(lcm_create(url.c_str())) {
  if (lcm_) {
    sub_ = lcm_subscribe(lcm_, channels::kVision, &on_vision, this);
    joint_state_sub_ = lcm_subscribe(lcm_, channels::kJointState, &on_joint_state, this);
  }
}

LcmRobotTransport::~LcmRobotTransport() {
  stop();
  if (lcm_ && sub_) lcm_unsubscribe(lcm_, sub_);
  if (lcm_ && joint_state_sub_) lcm_unsubscribe(lcm_, joint_state_sub_);
  if (lcm_) lcm_destroy(lcm_);
}

void LcmRobotTransport::on_vision(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  vision_t m{};
  if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
    t->bad_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  t->frames_.fetch_add(1, std::memory_order_relaxed);
  t->vision_.write(from_message(m));
}

void LcmRobotTransport::on_joint_state(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  joint_state_t m{};
  if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
    t->bad_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  // Late or repeated: keep the newer; more than 1 s back is a restarted simulator.
  const int64_t back = t->last_joint_state_utime_ - m.utime;
  if (back >= 0 && back < 1'000'000) return;
  t->last_joint_state_utime_ = m.utime;
  t->accel_.write({m.accel_m_s2[0], m.accel_m_s2[1], m.accel_m_s2[2]});
}

void LcmRobotTransport::start() {
  if (!lcm_ || running_.exchange(true)) return;
  io_ = std::thread([this] { io_loop(); });
}

void LcmRobotTransport::stop() {
  if (!running_.exchange(false)) return;
  if (io_.joinable()) io_.join();
}

template <class Msg>
void LcmRobotTransport::publish(const char* channel, const Msg& m) {
  const int n = msg::encode(m, buf_);
  if (n > 0 && lcm_publish(lcm_, channel, buf_.data(), static_cast<unsigned>(n)) == 0)
    published_.fetch_add(1, std::memory_order_relaxed);
}

void LcmRobotTransport::io_loop() {
  const int fd = lcm_get_fileno(lcm_);
  TargetsOut t;
  StepCommandIn c;
  behavior_t b{};
  while (running_.load(std::memory_order_relaxed)) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1) > 0 && (p.revents & POLLIN)) lcm_handle(lcm_);
    if (commands_.read(c)) publish(channels::kStepCommand, to_message(c));
    if (targets_.read(t)) {
      gait::WalkOutput w;
      w.joints = t.position_rad;
      w.clipped = t.clipped;
      publish(channels::kJointTargets, to_message(t.utime, t.seq, w));
    }
    if (behavior_.read(b)) publish(channels::kBehavior, b);
  }
}

}  // namespace quadfuzz::runtime
