#include "quadfuzz/runtime/lcm_robot_transport.hpp"

#include <poll.h>

#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

#include "quadfuzz/runtime/messages.hpp"

namespace quadfuzz::runtime {

RobotChannels RobotChannels::single() {
  RobotChannels c;
  c.vision = channels::kVision;
  c.joint_state = channels::kJointState;
  c.joint_targets = channels::kJointTargets;
  c.step_command = channels::kStepCommand;
  c.behavior = channels::kBehavior;
  return c;
}

RobotChannels RobotChannels::match(int team, int number) {
  auto own = [&](const char* base) { return channels::robot_channel(base, team, number); };
  RobotChannels c;
  c.vision = own(channels::kVision);
  c.joint_state = own(channels::kJointState);
  c.joint_targets = own(channels::kJointTargets);
  c.step_command = own(channels::kStepCommand);
  c.behavior = own(channels::kBehavior);
  c.team_out = own(channels::kTeam);
  c.team_in = own(channels::kTeamIn);
  c.game_state = channels::kGameState;
  return c;
}

LcmRobotTransport::LcmRobotTransport(const std::string& url, const RobotChannels& ch)
    : ch_(ch), lcm_(lcm_create(url.c_str())) {
  if (lcm_) {
    sub_ = lcm_subscribe(lcm_, ch_.vision.c_str(), &on_vision, this);
    joint_state_sub_ = lcm_subscribe(lcm_, ch_.joint_state.c_str(), &on_joint_state, this);
    if (!ch_.team_in.empty()) team_sub_ = lcm_subscribe(lcm_, ch_.team_in.c_str(), &on_team, this);
    if (!ch_.game_state.empty())
      game_state_sub_ = lcm_subscribe(lcm_, ch_.game_state.c_str(), &on_game_state, this);
  }
}

LcmRobotTransport::~LcmRobotTransport() {
  stop();
  for (lcm_subscription_t* s : {sub_, joint_state_sub_, team_sub_, game_state_sub_})
    if (lcm_ && s) lcm_unsubscribe(lcm_, s);
  if (lcm_) lcm_destroy(lcm_);
}

template <class Msg>
bool LcmRobotTransport::decode(const lcm_recv_buf_t* rbuf, Msg& m) noexcept {
  if (msg::decode(rbuf->data, static_cast<int>(rbuf->data_size), m)) return true;
  bad_.fetch_add(1, std::memory_order_relaxed);  // refused by decoding or validation
  return false;
}

void LcmRobotTransport::on_vision(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  vision_t m{};
  if (!t->decode(rbuf, m)) return;
  t->frames_.fetch_add(1, std::memory_order_relaxed);
  t->vision_.write(from_message(m));
}

void LcmRobotTransport::on_joint_state(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  joint_state_t m{};
  if (!t->decode(rbuf, m)) return;
  // Late or repeated: keep the newer; more than 1 s back is a restarted simulator.
  const int64_t back = t->last_joint_state_utime_ - m.utime;
  if (back >= 0 && back < 1'000'000) return;
  t->last_joint_state_utime_ = m.utime;
  t->accel_.write({m.accel_m_s2[0], m.accel_m_s2[1], m.accel_m_s2[2]});
}

void LcmRobotTransport::on_team(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  team_t m{};
  if (!t->decode(rbuf, m)) return;
  // The team model judges the sender (team, number, sequence) and counts what it refuses.
  if (!t->team_in_.push(from_message(m))) t->team_dropped_.fetch_add(1, std::memory_order_relaxed);
}

void LcmRobotTransport::on_game_state(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  auto* t = static_cast<LcmRobotTransport*>(self);
  game_state_t m{};
  if (!t->decode(rbuf, m)) return;
  t->game_state_.write(m);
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
void LcmRobotTransport::publish(const std::string& channel, const Msg& m) {
  const int n = msg::encode(m, buf_);
  if (n > 0 && lcm_publish(lcm_, channel.c_str(), buf_.data(), static_cast<unsigned>(n)) == 0)
    published_.fetch_add(1, std::memory_order_relaxed);
}

void LcmRobotTransport::io_loop() {
  const int fd = lcm_get_fileno(lcm_);
  TargetsOut t;
  StepCommandIn c;
  behavior_t b{};
  team_t team{};
  while (running_.load(std::memory_order_relaxed)) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1) > 0 && (p.revents & POLLIN)) lcm_handle(lcm_);
    if (commands_.read(c)) publish(ch_.step_command, to_message(c));
    if (targets_.read(t)) {
      gait::WalkOutput w;
      w.joints = t.position_rad;
      w.clipped = t.clipped;
      publish(ch_.joint_targets, to_message(t.utime, t.seq, w));
    }
    if (behavior_.read(b)) publish(ch_.behavior, b);
    if (team_out_.read(team) && !ch_.team_out.empty()) publish(ch_.team_out, team);
  }
}

}  // namespace quadfuzz::runtime
