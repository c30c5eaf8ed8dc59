// The byte-order check: every target encodes the sample messages into the same bytes as the
// host (tests/lcmtypes/data/encoded_golden.txt), and decodes those bytes back into the same
// fields -- on little-endian x86-64, mipsel, armhf, aarch64 and big-endian mips alike.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "encoded.hpp"

namespace quadfuzz {
namespace {

std::map<std::string, std::string> golden() {
  std::map<std::string, std::string> out;
  std::ifstream in(QF_SOURCE_DIR "/tests/lcmtypes/data/encoded_golden.txt");
  std::string type, hex;
  while (in >> type) {
    if (type[0] == '#') {
      std::getline(in, hex);
      continue;
    }
    in >> hex;
    out[type] = hex;
  }
  return out;
}

std::vector<unsigned char> bytes_of(const std::string& hex) {
  std::vector<unsigned char> b;
  for (size_t i = 0; i + 1 < hex.size(); i += 2)
    b.push_back(static_cast<unsigned char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return b;
}

TEST(LcmGolden, EncodingIsTheSameOnEveryTarget) {
  const auto want = golden();
  ASSERT_EQ(want.size(), 9u) << "tests/lcmtypes/data/encoded_golden.txt";
  for (const auto& [type, hex] : test::encoded_samples()) {
    ASSERT_TRUE(want.count(type)) << type;
    EXPECT_EQ(hex, want.at(type)) << type;
  }
}

TEST(LcmGolden, TheHostsBytesDecodeToTheSameFields) {
  const auto want = golden();
  ASSERT_TRUE(want.count("joint_targets_t") && want.count("truth_t") && want.count("vision_t"));
  auto decode = [](const std::string& hex, auto& msg) {
    const auto b = bytes_of(hex);
    return msg.decode(b.data(), 0, static_cast<int>(b.size())) == static_cast<int>(b.size());
  };
  joint_targets_t jt{};
  ASSERT_TRUE(decode(want.at("joint_targets_t"), jt));
  const joint_targets_t jt0 = test::sample_joint_targets();
  EXPECT_EQ(jt.utime, jt0.utime);
  EXPECT_EQ(jt.seq, jt0.seq);
  for (int i = 0; i < 15; ++i)
    EXPECT_EQ(jt.position_rad[i], jt0.position_rad[i]) << i;
  truth_t t{};
  ASSERT_TRUE(decode(want.at("truth_t"), t));
  EXPECT_EQ(t.robot_heading_rad, test::sample_truth().robot_heading_rad);
  EXPECT_EQ(t.ball_vy_m_s, test::sample_truth().ball_vy_m_s);
  vision_t v{};
  ASSERT_TRUE(decode(want.at("vision_t"), v));
  EXPECT_EQ(v.frame, test::sample_vision().frame);
  EXPECT_EQ(v.goal_width_px, test::sample_vision().goal_width_px);
  EXPECT_EQ(v.num_robots, 1);
  EXPECT_EQ(v.robots[0].bearing_rad, test::sample_vision().robots[0].bearing_rad);
  team_t tm{};
  ASSERT_TRUE(decode(want.at("team_t"), tm));
  EXPECT_EQ(tm.robot, 3);
  EXPECT_EQ(tm.ball_y_m, test::sample_team().ball_y_m);
  game_state_t g{};
  ASSERT_TRUE(decode(want.at("game_state_t"), g));
  EXPECT_EQ(g.score[0], 2);
  EXPECT_EQ(g.seconds_left, test::sample_game_state().seconds_left);
}

}  // namespace
}  // namespace quadfuzz
