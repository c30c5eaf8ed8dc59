// The fixed-point (and double) engine gives bit-identical results on every target: each
// line of tests/fuzzy/data/approach_golden.csv (written on x86-64 by make_fuzzy_golden) is
// recomputed here and must come out as the same text. Runs on the host and under qemu for
// mipsel, mips, armhf and aarch64.
#include <gtest/gtest.h>

#include <fstream>

#include "golden.hpp"

namespace quadfuzz::fuzzy {
namespace {

TEST(FuzzyGolden, EveryTargetComputesTheHostsBits) {
  std::string error;
  const auto e = golden::engines(QF_SOURCE_DIR "/config/approach_ball.fll", &error);
  ASSERT_TRUE(e) << error;
  const std::string table = QF_SOURCE_DIR "/tests/fuzzy/data/approach_golden.csv";
  std::ifstream in(table);
  ASSERT_TRUE(in) << table;
  std::string want;
  int lines = 0, differ = 0, number = 0;
  while (std::getline(in, want)) {
    ++number;
    if (want.empty() || want[0] == '#') continue;
    golden::Raw3 r{};
    ASSERT_EQ(std::sscanf(want.c_str(), "%d,%d,%d", &r[0], &r[1], &r[2]), 3)
        << table << ":" << number;
    const std::string got = golden::line(*e, r);
    ++lines;
    if (got != want && ++differ <= 5)
      ADD_FAILURE() << table << ":" << number << "\n  want " << want << "\n  got  " << got;
  }
  EXPECT_EQ(differ, 0) << "of " << lines << " lines";
  EXPECT_GT(lines, 1000);
}

}  // namespace
}  // namespace quadfuzz::fuzzy
