// config/gait.toml: the shipped file is the compiled defaults, key for key; a file changes
// what it names on its base; what the writer writes reads back exactly; bad files are named
// by line and key.
#include <gtest/gtest.h>

#include "quadfuzz/config/gait_config.hpp"
#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::config {
namespace {

const std::string kShippedGait = std::string(QF_SOURCE_DIR) + "/config/gait.toml";

TEST(GaitConfig, TheShippedFileHoldsTheCompiledDefaults) {
  const GaitLoad r = load_gait_params(kShippedGait);
  ASSERT_TRUE(r.params) << r.errors.at(0);
  EXPECT_EQ(*r.params, gait::GaitParams{});
}

TEST(GaitConfig, TheShippedFileNamesEveryKey) {
  std::vector<std::string> errors;
  const auto text = read_text_file(kShippedGait, errors);
  ASSERT_TRUE(text);
  const auto root = parse_toml(*text, kShippedGait, errors);
  ASSERT_TRUE(root);
  const auto keys = gait_param_keys();
  EXPECT_GE(keys.size(), 25u);  // 21 values and their 4 tables
  for (const std::string& k : keys)
    EXPECT_TRUE(root->at_path(k)) << k << " is not in " << kShippedGait;
}

TEST(GaitConfig, AFileChangesWhatItNamesOnTheBase) {
  gait::GaitParams base;
  base.turn_rad_s = 1.5;
  const GaitLoad r = parse_gait_params(
      "cycle_ticks = 40\nduty = 0.5\n[stance]\nfront_dx_m = 0.02\nbody_tilt_rad = 0.05\n"
      "[commands]\nforward_m_s = 0.3\n",
      "g.toml", base);
  ASSERT_TRUE(r.params) << r.errors.at(0);
  EXPECT_EQ(r.params->cycle_ticks, 40);
  EXPECT_DOUBLE_EQ(r.params->home_dx_front_m, 0.02);
  EXPECT_DOUBLE_EQ(r.params->home_dx_hind_m, gait::GaitParams{}.home_dx_hind_m);
  EXPECT_DOUBLE_EQ(r.params->body_tilt_rad, 0.05);
  EXPECT_DOUBLE_EQ(r.params->forward_m_s, 0.3);
  EXPECT_DOUBLE_EQ(r.params->turn_rad_s, 1.5);  // the base's
}

TEST(GaitConfig, WhatTheWriterWritesReadsBackExactly) {
  gait::GaitParams p;
  p.cycle_ticks = 44;
  p.duty = 21.0 / 44;  // a stance of 21 ticks, in a number with no short decimal
  p.forward_trim_rad_s = -0.0123;
  p.home_dx_hind_m = -0.00123456789;
  p.forward_m_s = 1.0 / 3.0;
  p.max_stroke_m = 0.1;
  p.pattern = gait::GaitPattern::kTrot;
  const std::string text = gait_params_toml(p, "a header\n\nof two paragraphs");
  EXPECT_EQ(text.rfind("# a header\n#\n# of two paragraphs\n", 0), 0u);
  const GaitLoad r = parse_gait_params(text, "written.toml");
  ASSERT_TRUE(r.params) << r.errors.at(0);
  EXPECT_EQ(*r.params, p);
  // ... and names every key the reader knows (a key the writer forgot would read back as the
  // default in silence).
  std::vector<std::string> errors;
  const auto root = parse_toml(text, "written.toml", errors);
  ASSERT_TRUE(root);
  for (const std::string& k : gait_param_keys())
    EXPECT_TRUE(root->at_path(k)) << k << " is not written";
}

TEST(GaitConfig, BadFilesAreNamedByLineAndKey) {
  auto first = [](const std::string& text) {
    const GaitLoad r = parse_gait_params(text, "g.toml");
    EXPECT_FALSE(r.params);
    return r.errors.empty() ? std::string() : r.errors[0];
  };
  EXPECT_EQ(first("[stance]\nheight = 0.1\n").rfind("g.toml:2: stance.height: unknown key", 0), 0u);
  EXPECT_EQ(first("tick_s = 0.01\n").rfind("g.toml:1: tick_s: unknown key", 0), 0u);
  EXPECT_EQ(first("duty = 1.5\n"), "g.toml:1: duty: expected a number in [0, 1]");
  EXPECT_EQ(first("duty = 1.0\n"), "g.toml: gait.duty: expected 0 < duty < 1");
  EXPECT_EQ(first("cycle_ticks = 48\nduty = 0.45\n"),
            "g.toml: gait.duty: duty x cycle_ticks must be a whole number of ticks (the stance)");
  EXPECT_EQ(first("pattern = \"gallop\"\n"), "g.toml:1: pattern: expected \"trot\" or \"walk\"");
  EXPECT_EQ(first("cycle_ticks = 2\n"), "g.toml:1: cycle_ticks: expected an integer in [4, 1000]");
  EXPECT_EQ(first("[limits]\nmax_stroke_m = \"far\"\n"),
            "g.toml:2: limits.max_stroke_m: expected a number in [0, 0.5] m");
  const GaitLoad missing = load_gait_params("/nonexistent/gait.toml");
  EXPECT_FALSE(missing.params);
  EXPECT_EQ(missing.errors.at(0), "/nonexistent/gait.toml: cannot open for reading");
}

}  // namespace
}  // namespace quadfuzz::config
