// Every message type: encode -> decode keeps every field; truncated, corrupted or
// trailing-byte buffers are rejected with an error, never a crash or a garbage value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "sample_messages.hpp"

namespace quadfuzz {
namespace {

using test::encode;

// Field-by-field equality, so a dropped or reordered field names itself in the failure.
void expect_same(const vision_t& a, const vision_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.ball_seen, b.ball_seen);
  EXPECT_EQ(a.ball_px, b.ball_px);
  EXPECT_EQ(a.ball_bearing_rad, b.ball_bearing_rad);
  EXPECT_EQ(a.ball_elevation_rad, b.ball_elevation_rad);
  EXPECT_EQ(a.head_tilt_rad, b.head_tilt_rad);
  EXPECT_EQ(a.head_pan_rad, b.head_pan_rad);
  EXPECT_EQ(a.head_nod_rad, b.head_nod_rad);
  EXPECT_EQ(a.goal_seen, b.goal_seen);
  EXPECT_EQ(a.goal_bearing_rad, b.goal_bearing_rad);
  EXPECT_EQ(a.goal_width_px, b.goal_width_px);
  EXPECT_EQ(a.num_landmarks, b.num_landmarks);
  for (int i = 0; i < vision_t::MAX_LANDMARKS; ++i) {
    EXPECT_EQ(a.landmarks[i].kind, b.landmarks[i].kind) << i;
    EXPECT_EQ(a.landmarks[i].top_colour, b.landmarks[i].top_colour) << i;
    EXPECT_EQ(a.landmarks[i].bottom_colour, b.landmarks[i].bottom_colour) << i;
    EXPECT_EQ(a.landmarks[i].bearing_rad, b.landmarks[i].bearing_rad) << i;
    EXPECT_EQ(a.landmarks[i].elevation_rad, b.landmarks[i].elevation_rad) << i;
    EXPECT_EQ(a.landmarks[i].size_px, b.landmarks[i].size_px) << i;
  }
  EXPECT_EQ(a.num_robots, b.num_robots);
  for (int i = 0; i < vision_t::MAX_ROBOTS; ++i) {
    EXPECT_EQ(a.robots[i].team, b.robots[i].team) << i;
    EXPECT_EQ(a.robots[i].bearing_rad, b.robots[i].bearing_rad) << i;
    EXPECT_EQ(a.robots[i].elevation_rad, b.robots[i].elevation_rad) << i;
    EXPECT_EQ(a.robots[i].size_px, b.robots[i].size_px) << i;
  }
  EXPECT_EQ(a.num_line_points, b.num_line_points);
  for (int i = 0; i < vision_t::MAX_LINE_POINTS; ++i) {
    EXPECT_EQ(a.line_points[i].bearing_rad, b.line_points[i].bearing_rad) << i;
    EXPECT_EQ(a.line_points[i].elevation_rad, b.line_points[i].elevation_rad) << i;
  }
}

void expect_same(const team_t& a, const team_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.team, b.team);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(a.pose_sigma_m, b.pose_sigma_m);
  EXPECT_EQ(a.pose_sigma_heading_rad, b.pose_sigma_heading_rad);
  EXPECT_EQ(a.ball_known, b.ball_known);
  EXPECT_EQ(a.ball_x_m, b.ball_x_m);
  EXPECT_EQ(a.ball_y_m, b.ball_y_m);
  EXPECT_EQ(a.ball_age_s, b.ball_age_s);
  EXPECT_EQ(a.role, b.role);
  EXPECT_EQ(a.intention, b.intention);
  EXPECT_EQ(a.cost_to_ball_s, b.cost_to_ball_s);
}

void expect_same(const game_state_t& a, const game_state_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.half, b.half);
  EXPECT_EQ(a.seconds_left, b.seconds_left);
  EXPECT_EQ(a.kickoff_team, b.kickoff_team);
  EXPECT_EQ(a.score[0], b.score[0]);
  EXPECT_EQ(a.score[1], b.score[1]);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_EQ(a.outs, b.outs);
  EXPECT_EQ(a.kickoffs, b.kickoffs);
  for (int t = 0; t < 2; ++t)
    for (int n = 0; n < 4; ++n)
      EXPECT_EQ(a.held[t][n], b.held[t][n]) << "team " << t << " number " << n + 1;
}
void expect_same(const step_command_t& a, const step_command_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.command, b.command);
}
void expect_same(const joint_targets_t& a, const joint_targets_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  for (int i = 0; i < 15; ++i)
    EXPECT_EQ(a.position_rad[i], b.position_rad[i]) << "joint " << i;
  EXPECT_EQ(a.clipped, b.clipped);
}
void expect_same(const joint_state_t& a, const joint_state_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  for (int i = 0; i < 15; ++i) {
    EXPECT_EQ(a.position_rad[i], b.position_rad[i]) << "joint " << i;
    EXPECT_EQ(a.velocity_rad_s[i], b.velocity_rad_s[i]) << "joint " << i;
  }
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(a.accel_m_s2[i], b.accel_m_s2[i]) << "axis " << i;
}
void expect_same(const truth_t& a, const truth_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.robot_x_m, b.robot_x_m);
  EXPECT_EQ(a.robot_y_m, b.robot_y_m);
  EXPECT_EQ(a.robot_z_m, b.robot_z_m);
  EXPECT_EQ(a.robot_heading_rad, b.robot_heading_rad);
  EXPECT_EQ(a.robot_roll_rad, b.robot_roll_rad);
  EXPECT_EQ(a.robot_pitch_rad, b.robot_pitch_rad);
  EXPECT_EQ(a.ball_x_m, b.ball_x_m);
  EXPECT_EQ(a.ball_y_m, b.ball_y_m);
  EXPECT_EQ(a.ball_vx_m_s, b.ball_vx_m_s);
  EXPECT_EQ(a.ball_vy_m_s, b.ball_vy_m_s);
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.scored, b.scored);
}
void expect_same(const behavior_t& a, const behavior_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.previous_state, b.previous_state);
  EXPECT_EQ(a.transitions, b.transitions);
  EXPECT_EQ(a.state_time_s, b.state_time_s);
  EXPECT_EQ(a.theta_deg, b.theta_deg);
  EXPECT_EQ(a.ball_px, b.ball_px);
  EXPECT_EQ(a.alpha_deg, b.alpha_deg);
  EXPECT_EQ(a.rule_fired, b.rule_fired);
  EXPECT_EQ(a.flc_output, b.flc_output);
  EXPECT_EQ(a.num_fired, b.num_fired);
  for (int i = 0; i < 27; ++i)
    EXPECT_EQ(a.rule_strength[i], b.rule_strength[i]) << "rule " << i;
  EXPECT_EQ(a.command, b.command);
  EXPECT_EQ(a.nan_inputs, b.nan_inputs);
  EXPECT_EQ(a.no_rule_fired, b.no_rule_fired);
  EXPECT_EQ(a.stale_vision, b.stale_vision);
  EXPECT_EQ(a.bad_messages, b.bad_messages);
  EXPECT_EQ(a.stale_frames, b.stale_frames);
  EXPECT_EQ(a.tilt_trips, b.tilt_trips);
  EXPECT_EQ(a.pose_valid, b.pose_valid);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(a.pose_sigma_m, b.pose_sigma_m);
  EXPECT_EQ(a.role, b.role);
  EXPECT_EQ(a.intention, b.intention);
  EXPECT_EQ(a.role_switches, b.role_switches);
  EXPECT_EQ(a.unsticks, b.unsticks);
  EXPECT_EQ(a.team_heard, b.team_heard);
  EXPECT_EQ(a.team_rejected, b.team_rejected);
  EXPECT_EQ(a.blocks, b.blocks);
  EXPECT_EQ(a.passes, b.passes);
}
void expect_same(const learning_t& a, const learning_t& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.stage, b.stage);
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.generations_total, b.generations_total);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.mean_fitness, b.mean_fitness);
  EXPECT_EQ(a.elapsed_s, b.elapsed_s);
}

template <class Msg>
struct Sample;
template <>
struct Sample<vision_t> {
  static vision_t make() { return test::sample_vision(); }
};
template <>
struct Sample<step_command_t> {
  static step_command_t make() { return test::sample_step_command(); }
};
template <>
struct Sample<joint_targets_t> {
  static joint_targets_t make() { return test::sample_joint_targets(); }
};
template <>
struct Sample<joint_state_t> {
  static joint_state_t make() { return test::sample_joint_state(); }
};
template <>
struct Sample<truth_t> {
  static truth_t make() { return test::sample_truth(); }
};
template <>
struct Sample<behavior_t> {
  static behavior_t make() { return test::sample_behavior(); }
};
template <>
struct Sample<learning_t> {
  static learning_t make() { return test::sample_learning(); }
};
template <>
struct Sample<team_t> {
  static team_t make() { return test::sample_team(); }
};
template <>
struct Sample<game_state_t> {
  static game_state_t make() { return test::sample_game_state(); }
};

template <class Msg>
class MessageTest : public ::testing::Test {};
using AllMessages = ::testing::Types<vision_t, step_command_t, joint_targets_t, joint_state_t,
                                     truth_t, behavior_t, learning_t, team_t, game_state_t>;
TYPED_TEST_SUITE(MessageTest, AllMessages);

TYPED_TEST(MessageTest, SampleIsValid) {
  EXPECT_EQ(msg::validate(Sample<TypeParam>::make()), nullptr);
}

TYPED_TEST(MessageTest, RoundTripPreservesEveryField) {
  const TypeParam sent = Sample<TypeParam>::make();
  const auto buf = encode(sent);
  ASSERT_EQ(static_cast<int>(buf.size()), sent.getEncodedSize());
  TypeParam got{};
  const auto r = msg::decode(buf.data(), static_cast<int>(buf.size()), got);
  ASSERT_TRUE(r) << r.error;
  expect_same(sent, got);
  EXPECT_EQ(encode(got), buf) << "re-encoding the decoded message changed its bytes";
}

TYPED_TEST(MessageTest, EveryTruncationIsRejected) {
  const auto buf = encode(Sample<TypeParam>::make());
  for (size_t n = 0; n < buf.size(); ++n) {
    TypeParam got{};
    EXPECT_FALSE(msg::decode(buf.data(), static_cast<int>(n), got)) << "accepted " << n << " bytes";
  }
}

TYPED_TEST(MessageTest, TrailingBytesAreRejected) {
  auto buf = encode(Sample<TypeParam>::make());
  buf.push_back(0);
  TypeParam got{};
  EXPECT_FALSE(msg::decode(buf.data(), static_cast<int>(buf.size()), got));
}

TYPED_TEST(MessageTest, CorruptedFingerprintIsRejected) {
  const auto good = encode(Sample<TypeParam>::make());
  for (size_t byte = 0; byte < 8; ++byte) {
    auto buf = good;
    buf[byte] ^= 0x5a;
    TypeParam got{};
    EXPECT_FALSE(msg::decode(buf.data(), static_cast<int>(buf.size()), got)) << "byte " << byte;
  }
}

// Random corruption of the payload: LCM has no checksum, so some flips decode. Nothing may
// crash (this runs under ASan/UBSan too), some corruption must be caught, and whatever is
// accepted is exactly what the bytes say (decoding is faithful: it re-encodes to the same bytes).
TYPED_TEST(MessageTest, RandomCorruptionNeverYieldsAnInvalidMessage) {
  const auto good = encode(Sample<TypeParam>::make());
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<size_t> pos(0, good.size() - 1);
  std::uniform_int_distribution<int> val(0, 255);
  int rejected = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    auto buf = good;
    const int flips = 1 + trial % 4;
    for (int f = 0; f < flips; ++f)
      buf[pos(rng)] = static_cast<unsigned char>(val(rng));
    TypeParam got{};
    if (msg::decode(buf.data(), static_cast<int>(buf.size()), got)) {
      EXPECT_EQ(encode(got), buf);
    } else {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0) << "no corruption was ever detected";
}

TEST(Validation, RejectsOutOfRangeCommandCode) {
  auto m = test::sample_step_command();
  m.command = 97;
  const auto buf = encode(m);
  step_command_t got{};
  const auto r = msg::decode(buf.data(), static_cast<int>(buf.size()), got);
  ASSERT_FALSE(r);
  EXPECT_NE(std::strstr(r.error, "step_command_t.command"), nullptr) << r.error;
  m.command = -1;
  EXPECT_NE(msg::validate(m), nullptr);
  for (int8_t c = 0; c < step_command_t::NUM_COMMANDS; ++c) {
    m.command = c;
    EXPECT_EQ(msg::validate(m), nullptr) << int(c);
  }
}

TEST(Validation, RejectsNonFiniteVision) {
  auto m = test::sample_vision();
  m.ball_px = std::numeric_limits<double>::quiet_NaN();
  const auto buf = encode(m);
  vision_t got{};
  const auto r = msg::decode(buf.data(), static_cast<int>(buf.size()), got);
  ASSERT_FALSE(r);
  EXPECT_NE(std::strstr(r.error, "vision_t.ball_px"), nullptr) << r.error;
  // An unseen ball's fields carry no meaning and are not checked.
  m.ball_seen = 0;
  EXPECT_EQ(msg::validate(m), nullptr);
  m.head_pan_rad = std::numeric_limits<double>::infinity();
  EXPECT_NE(std::strstr(msg::validate(m), "head_pan_rad"), nullptr);
}

TEST(Validation, RejectsABadLandmarkNamingItsField) {
  auto bad = [](auto change) {
    auto m = test::sample_vision();
    change(m);
    const char* e = msg::validate(m);
    return std::string(e ? e : "");
  };
  EXPECT_EQ(bad([](vision_t&) {}), "");
  EXPECT_NE(bad([](vision_t& m) { m.num_landmarks = 9; }).find("num_landmarks"), std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.num_landmarks = -1; }).find("num_landmarks"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.landmarks[1].kind = 4; }).find("kind"), std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.landmarks[0].top_colour = 3; }).find("colour"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.landmarks[0].bearing_rad = NAN; }).find("bearing_rad"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.landmarks[1].size_px = -1; }).find("size_px"),
            std::string::npos);
  // Beyond num_landmarks nothing is read.
  EXPECT_EQ(bad([](vision_t& m) { m.landmarks[5].size_px = NAN; }), "");
  // The robots seen, likewise.
  EXPECT_NE(bad([](vision_t& m) { m.num_robots = 5; }).find("num_robots"), std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.robots[0].team = 2; }).find("robots[].team"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.robots[0].size_px = -1; }).find("robots[].size_px"),
            std::string::npos);
  EXPECT_EQ(bad([](vision_t& m) { m.robots[2].bearing_rad = NAN; }), "");
  // The field lines' points, likewise.
  EXPECT_NE(bad([](vision_t& m) { m.num_line_points = 13; }).find("num_line_points"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) { m.num_line_points = -1; }).find("num_line_points"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) {
              m.line_points[1].elevation_rad = INFINITY;
            }).find("line_points[].elevation_rad"),
            std::string::npos);
  EXPECT_NE(bad([](vision_t& m) {
              m.line_points[0].bearing_rad = NAN;
            }).find("line_points[].bearing_rad"),
            std::string::npos);
  EXPECT_EQ(bad([](vision_t& m) { m.line_points[7].bearing_rad = NAN; }), "");
}

TEST(Validation, RejectsABadTeamOrGameMessageNamingItsField) {
  auto team = [](auto change) {
    team_t m = test::sample_team();
    change(m);
    const char* e = msg::validate(m);
    return std::string(e ? e : "");
  };
  EXPECT_EQ(team([](team_t&) {}), "");
  EXPECT_NE(team([](team_t& m) { m.team = 2; }).find("team_t.team"), std::string::npos);
  EXPECT_NE(team([](team_t& m) { m.x_m = NAN; }).find("x_m"), std::string::npos);
  EXPECT_NE(team([](team_t& m) { m.role = 4; }).find("team_t.role"), std::string::npos);
  EXPECT_NE(team([](team_t& m) { m.intention = -1; }).find("intention"), std::string::npos);
  EXPECT_NE(team([](team_t& m) { m.ball_age_s = -1; }).find("ball_age_s"), std::string::npos);
  EXPECT_NE(team([](team_t& m) { m.ball_known = 3; }).find("ball_known"), std::string::npos);
  // The robot number is the receiver's to judge (TeamModel: an unknown robot is counted).
  EXPECT_EQ(team([](team_t& m) { m.robot = 9; }), "");
  game_state_t g = test::sample_game_state();
  g.state = 7;
  EXPECT_NE(std::string(msg::validate(g)).find("game_state_t.state"), std::string::npos);
  g = test::sample_game_state();
  g.half = 3;
  EXPECT_NE(std::string(msg::validate(g)).find("half"), std::string::npos);
  g = test::sample_game_state();
  g.score[1] = -1;
  EXPECT_NE(std::string(msg::validate(g)).find("score"), std::string::npos);
  g = test::sample_game_state();
  g.kickoffs = -1;
  EXPECT_NE(std::string(msg::validate(g)).find("kickoffs"), std::string::npos);
  g = test::sample_game_state();
  g.held[0][3] = 2;
  EXPECT_NE(std::string(msg::validate(g)).find("game_state_t.held"), std::string::npos);
  // behavior_t's team layer and pose: -1 means no team layer; below that, or a code beyond
  // the last, or a pose that is not finite, is named.
  auto behavior = [](auto change) {
    behavior_t m = test::sample_behavior();
    change(m);
    const char* e = msg::validate(m);
    return std::string(e ? e : "");
  };
  EXPECT_EQ(behavior([](behavior_t& m) { m.role = m.intention = -1; }), "");
  EXPECT_NE(behavior([](behavior_t& m) { m.role = -2; }).find("behavior_t.role"),
            std::string::npos);
  EXPECT_NE(behavior([](behavior_t& m) {
              m.intention = team_t::NUM_INTENTIONS;
            }).find("behavior_t.intention"),
            std::string::npos);
  EXPECT_NE(behavior([](behavior_t& m) { m.y_m = INFINITY; }).find("behavior_t.x_m/y_m"),
            std::string::npos);
  EXPECT_NE(behavior([](behavior_t& m) { m.pose_sigma_m = -0.1; }).find("pose_sigma_m"),
            std::string::npos);
  EXPECT_NE(behavior([](behavior_t& m) { m.team_rejected = -1; }).find("team counters"),
            std::string::npos);
}

TEST(Validation, RejectsNonBooleanAndBadCounters) {
  auto v = test::sample_vision();
  v.goal_seen = 5;
  EXPECT_NE(std::strstr(msg::validate(v), "goal_seen"), nullptr);
  auto b = test::sample_behavior();
  b.rule_strength[3] = 1.5;
  EXPECT_NE(std::strstr(msg::validate(b), "rule_strength"), nullptr);
  b = test::sample_behavior();
  b.num_fired = 28;
  EXPECT_NE(std::strstr(msg::validate(b), "num_fired"), nullptr);
  b = test::sample_behavior();
  b.state = behavior_t::NUM_STATES;
  EXPECT_NE(std::strstr(msg::validate(b), "behavior_t.state"), nullptr);
  auto t = test::sample_joint_targets();
  t.position_rad[14] = std::nan("");
  EXPECT_NE(std::strstr(msg::validate(t), "position_rad"), nullptr);
  auto l = test::sample_learning();
  l.stage = 2;
  EXPECT_NE(std::strstr(msg::validate(l), "stage"), nullptr);
}

TEST(Validation, WrongTypeIsRejected) {
  const auto buf = encode(test::sample_step_command());
  vision_t got{};
  EXPECT_FALSE(msg::decode(buf.data(), static_cast<int>(buf.size()), got));
  EXPECT_FALSE(msg::decode<vision_t>(nullptr, 10, got));
}

}  // namespace
}  // namespace quadfuzz
