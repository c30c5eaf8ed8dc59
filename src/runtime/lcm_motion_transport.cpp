#include "quadfuzz/runtime/lcm_motion_transport.hpp"

#include <poll.h>

#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>
#include <vector>

namespace quadfuzz::runtime {

LcmMotionTransport::LcmMotionTransport(const std::string& url)
    : lcm_(lcm_create(url.c_str())), owns_(true) {
  if (lcm_) sub_ = lcm_subscribe(lcm_, channels::kStepCommand, &on_command, this);
}

LcmMotionTransport::LcmMotionTransport(lcm_t* bus) : lcm_(bus), owns_(false) {
  if (lcm_) sub_ = lcm_subscribe(lcm_, channels::kStepCommand, &on_command, this);
}

LcmMotionTransport::~LcmMotionTransport() {
  stop();
  if (lcm_ && sub_) lcm_unsubscribe(lcm_, sub_);
  if (lcm_ && owns_) lcm_destroy(lcm_);
}

void LcmMotionTransport::on_command(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmMotionTransport*>(self);
  step_command_t m{};
  if (!msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) {
    t->bad_messages_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  t->received_.fetch_add(1, std::memory_order_relaxed);
  if (!t->commands_.write(StepCommandIn{m.utime, m.seq, static_cast<gait::StepCommand>(m.command)}))
    t->superseded_.fetch_add(1, std::memory_order_relaxed);
}

void LcmMotionTransport::start() {
  if (!lcm_ || running_.exchange(true)) return;
  io_ = std::thread([this] { io_loop(); });
}

void LcmMotionTransport::stop() {
  if (!running_.exchange(false)) return;
  if (io_.joinable()) io_.join();
}

void LcmMotionTransport::io_loop() {
  const int fd = lcm_get_fileno(lcm_);
  std::vector<unsigned char> buf;
  joint_targets_t out{};
  TargetsOut t;
  while (running_.load(std::memory_order_relaxed)) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1) > 0 && (p.revents & POLLIN)) lcm_handle(lcm_);
    if (targets_.read(t)) {
      out.utime = t.utime;
      out.seq = t.seq;
      for (size_t i = 0; i < t.position_rad.size(); ++i)
        out.position_rad[i] = t.position_rad[i];
      out.clipped = t.clipped;
      const int n = msg::encode(out, buf);
      if (n > 0 &&
          lcm_publish(lcm_, channels::kJointTargets, buf.data(), static_cast<unsigned>(n)) == 0)
        published_.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

}  // namespace quadfuzz::runtime
