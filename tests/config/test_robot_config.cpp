// config/robot.toml: the shipped file is the defaults, key for key; a file changes what it
// names and nothing else; bad files are named by line and key.
#include <gtest/gtest.h>

#include "quadfuzz/config/robot_config.hpp"
#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::config {
namespace {

const std::string kShipped = std::string(QF_SOURCE_DIR) + "/config/robot.toml";

TEST(RobotConfig, TheShippedFileHoldsEveryDefault) {
  const RobotConfigLoad r = load_robot_config(kShipped);
  ASSERT_TRUE(r.config) << r.errors.at(0);
  const runtime::RobotConfig defaults;
  EXPECT_EQ(r.config->behavior, defaults.behavior);
  EXPECT_EQ(r.config->settle_cycles, defaults.settle_cycles);
  EXPECT_EQ(r.config->tilt_guard_rad, defaults.tilt_guard_rad);
  EXPECT_EQ(r.config->tilt_reaction, defaults.tilt_reaction);
  EXPECT_EQ(r.config->tilt_hold_steps, defaults.tilt_hold_steps);
}

TEST(RobotConfig, TheShippedFileNamesEveryKey) {
  std::vector<std::string> errors;
  const auto text = read_text_file(kShipped, errors);
  ASSERT_TRUE(text);
  const auto root = parse_toml(*text, kShipped, errors);
  ASSERT_TRUE(root);
  const auto keys = robot_config_keys();
  EXPECT_GT(keys.size(), 40u);
  for (const std::string& k : keys)
    EXPECT_TRUE(root->at_path(k)) << k << " is not in " << kShipped;
}

TEST(RobotConfig, AFileChangesWhatItNamesOnTheBase) {
  runtime::RobotConfig base;
  base.behavior.far_m = 0.9;
  base.delay_steps = 2;
  const RobotConfigLoad r = parse_robot_config(
      "settle_cycles = 3\n[attacker]\nnear_m = 0.3\nkick_steps = 5\n[head]\nmax_rate_rad_s = 2.0\n"
      "[map]\nball_forget_s = 6\nodometry = \"stance\"\n[head_geometry]\ncamera_x_m = 0.08\n"
      "[safety]\ntilt_guard_deg = 10\ntilt_reaction = \"BACKWARD\"\n",
      "r.toml", base);
  ASSERT_TRUE(r.config) << r.errors.at(0);
  const runtime::RobotConfig& c = *r.config;
  EXPECT_EQ(c.settle_cycles, 3);
  EXPECT_DOUBLE_EQ(c.behavior.near_m, 0.3);
  EXPECT_EQ(c.behavior.kick_steps, 5);
  EXPECT_DOUBLE_EQ(c.behavior.head.max_rate_rad_s, 2.0);
  EXPECT_DOUBLE_EQ(c.behavior.map.ball_forget_s, 6.0);
  EXPECT_EQ(c.behavior.map.odometry, behaviors::MapOdometry::kStance);
  EXPECT_DOUBLE_EQ(c.behavior.map.head.camera_x_m, 0.08);
  EXPECT_DOUBLE_EQ(c.behavior.far_m, 0.9);  // the base's, not the default's
  EXPECT_EQ(c.delay_steps, 2);
  EXPECT_DOUBLE_EQ(c.tilt_guard_rad, 10 * M_PI / 180);
  EXPECT_EQ(c.tilt_reaction, gait::StepCommand::kBackward);
  EXPECT_EQ(c.tilt_hold_steps, 1);
  EXPECT_DOUBLE_EQ(c.behavior.aligned_deg, runtime::RobotConfig{}.behavior.aligned_deg);
}

TEST(RobotConfig, BadFilesAreNamedByLineAndKey) {
  auto first = [](const std::string& text) {
    const RobotConfigLoad r = parse_robot_config(text, "r.toml");
    EXPECT_FALSE(r.config);
    return r.errors.empty() ? std::string() : r.errors[0];
  };
  EXPECT_EQ(first("[attacker]\nnear = 0.3\n")
                .rfind("r.toml:2: attacker.near: unknown key (expected one of ball_lost_s,", 0),
            0u);
  EXPECT_EQ(first("[kick]\nsteer_deg = 200\n"),
            "r.toml:2: kick.steer_deg: expected a number in [0, 180] deg");
  EXPECT_EQ(first("[localisation]\nmax_line_points = 17\n"),
            "r.toml:2: localisation.max_line_points: expected an integer in [0, 16]");
  EXPECT_EQ(first("[localisation]\nlines = 1\n").rfind("r.toml:2: localisation.lines:", 0), 0u);
  EXPECT_EQ(first("[attacker]\nkick_steps = 0\n"),
            "r.toml:2: attacker.kick_steps: expected an integer in [1, 100]");
  EXPECT_EQ(first("[attacker]\nnear_m = 0.7\n"),
            "r.toml: attacker.near_m (0.700000) must be below attacker.far_m (0.650000)");
  EXPECT_EQ(first("[head]\nmin_tilt_rad = 0.1\n"),
            "r.toml: head.min_tilt_rad (0.100000) must be below head.max_tilt_rad (0.050000)");
  EXPECT_EQ(first("[gait]\ntick_s = 0.01\n").rfind("r.toml:1: gait: unknown key", 0), 0u);
  EXPECT_EQ(first("[map]\nodometry = \"legs\"\n"),
            "r.toml:2: map.odometry: expected \"commanded\" or \"stance\"");
  EXPECT_EQ(first("[map\n").rfind("r.toml:1: ", 0), 0u);
  const RobotConfigLoad missing = load_robot_config("/nonexistent/robot.toml");
  EXPECT_FALSE(missing.config);
  EXPECT_EQ(missing.errors.at(0), "/nonexistent/robot.toml: cannot open for reading");
}

}  // namespace
}  // namespace quadfuzz::config
