#include "bus_robots.hpp"

#include <poll.h>

#include <quadfuzz/joint_targets_t.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

#include "quadfuzz/runtime/messages.hpp"
#include "quadfuzz/runtime/sim_messages.hpp"

namespace quadfuzz::match::detail {

BusRobots::BusRobots(lcm_t* bus, const std::vector<std::pair<int, int>>& who) : bus_(bus) {
  for (const auto& [team, number] : who) {
    Robot r;
    r.team = team;
    r.number = number;
    r.ch = runtime::RobotChannels::match(team, number);  // the robot program's own
    rs_.push_back(std::move(r));
  }
  for (size_t i = 0; i < rs_.size(); ++i) {
    const Robot& r = rs_[i];
    for (const auto& [channel, kind] :
         {std::pair{&r.ch.joint_targets, Kind::kTargets},
          std::pair{&r.ch.behavior, Kind::kBehavior}, std::pair{&r.ch.team_out, Kind::kTeam}}) {
      Sub& s = subs_.emplace_back(Sub{this, static_cast<int>(i), kind});
      s.sub = lcm_subscribe(bus_, channel->c_str(), &BusRobots::on_message, &s);
    }
  }
}

BusRobots::~BusRobots() {
  for (const Sub& s : subs_)
    if (s.sub) lcm_unsubscribe(bus_, s.sub);
}

void BusRobots::on_message(const lcm_recv_buf_t* rbuf, const char*, void* sub) {
  const Sub& s = *static_cast<const Sub*>(sub);
  s.self->receive(s, rbuf->data, static_cast<int>(rbuf->data_size));
}

void BusRobots::receive(const Sub& s, const void* data, int size) {
  Robot& r = rs_[static_cast<size_t>(s.robot)];
  switch (s.kind) {
    case Kind::kTargets: {
      joint_targets_t m{};
      if (!msg::decode(data, size, m)) {
        ++r.targets_rejected;
        return;
      }
      ++r.targets_received;
      if (!r.gate.take(m.seq, now_us_)) return;  // late or repeated: the servos keep the newer
      for (int j = 0; j < gait::kNumJoints; ++j)
        r.latest[static_cast<size_t>(j)] = m.position_rad[j];
      r.fresh = true;
      return;
    }
    case Kind::kBehavior: {
      behavior_t m{};
      if (!msg::decode(data, size, m)) {
        ++r.behaviors_rejected;
        return;
      }
      r.decided.push_back(m);
      return;
    }
    case Kind::kTeam: {
      team_t m{};
      // On a robot's own channel only its own messages: another sender's is refused (the
      // wireless carries what a robot says, not what it says of others).
      if (!msg::decode(data, size, m) || m.team != r.team || m.robot != r.number) {
        ++r.team_rejected;
        return;
      }
      r.sent.push_back(m);
      return;
    }
  }
}

void BusRobots::begin_tick(int64_t utime) {
  now_us_ = utime;
  pollfd p{lcm_get_fileno(bus_), POLLIN, 0};
  while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN))
    lcm_handle(bus_);
}

template <class Msg>
void BusRobots::publish(const std::string& channel, const Msg& m) {
  const int n = msg::encode(m, buf_);
  if (n > 0) lcm_publish(bus_, channel.c_str(), buf_.data(), static_cast<unsigned>(n));
}

void BusRobots::game_state(const game_state_t& m) {
  publish(channels::kGameState, m);
}

void BusRobots::vision(int i, const behaviors::VisionFrame& frame) {
  publish(rs_[static_cast<size_t>(i)].ch.vision, runtime::to_message(frame));
}

bool BusRobots::tick(int i, const sim::JointState& js, bool, int64_t utime,
                     gait::JointArray& targets) {
  Robot& r = rs_[static_cast<size_t>(i)];
  publish(r.ch.joint_state, runtime::joint_state_message(utime, js));
  if (!r.fresh) return false;
  r.fresh = false;
  targets = r.latest;
  return true;
}

std::optional<behavior_t> BusRobots::decision(int i) {
  std::deque<behavior_t>& q = rs_[static_cast<size_t>(i)].decided;
  if (q.empty()) return std::nullopt;
  const behavior_t d = q.front();
  q.pop_front();
  return d;
}

void BusRobots::sent(int64_t, const std::function<void(int, const team_t&)>& take) {
  for (size_t i = 0; i < rs_.size(); ++i) {
    for (const team_t& m : rs_[i].sent)
      take(static_cast<int>(i), m);
    rs_[i].sent.clear();
  }
}

void BusRobots::hear(int i, const team_t& m, int64_t) {
  publish(rs_[static_cast<size_t>(i)].ch.team_in, m);
}

void BusRobots::figures(std::vector<RobotFigures>& robots) const {
  for (size_t i = 0; i < robots.size() && i < rs_.size(); ++i) {
    robots[i].targets_received = rs_[i].targets_received;
    robots[i].targets_rejected = rs_[i].targets_rejected + rs_[i].gate.counts().reordered;
    robots[i].behaviors_rejected = rs_[i].behaviors_rejected;
    robots[i].team_rejected = rs_[i].team_rejected;
  }
}

}  // namespace quadfuzz::match::detail
