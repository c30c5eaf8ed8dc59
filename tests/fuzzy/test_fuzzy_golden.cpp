// The fixed-point (and double) engine gives bit-identical results on every target: each
// line of a golden table (written on x86-64 by make_fuzzy_golden) is recomputed here and must
// come out as the same text. Two tables: the paper's form (config/approach_ball.fll: centre of
// area over seven singletons) and the shipped improved form
// (config/approach_strongest_learned.fll: the strongest rule over nine commands). Runs on the
// host and under qemu for mipsel, mips, armhf and aarch64.
#include <gtest/gtest.h>

#include <fstream>

#include "golden.hpp"

namespace quadfuzz::fuzzy {
namespace {

struct Table {
  const char* fll;    // under the source tree
  const char* table;  // under the source tree
};
void PrintTo(const Table& t, std::ostream* os) {
  *os << t.fll;
}

class FuzzyGolden : public ::testing::TestWithParam<Table> {};

TEST_P(FuzzyGolden, EveryTargetComputesTheHostsBits) {
  const std::string fll = std::string(QF_SOURCE_DIR "/") + GetParam().fll;
  const std::string table = std::string(QF_SOURCE_DIR "/") + GetParam().table;
  std::string error;
  const auto e = golden::engines(fll, &error);
  ASSERT_TRUE(e) << error;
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
  EXPECT_EQ(differ, 0) << "of " << lines << " lines (after a deliberate change of the engine or "
                       << "of " << GetParam().fll << ", on the host: make_fuzzy_golden "
                       << GetParam().fll << " > " << GetParam().table << ")";
  EXPECT_GT(lines, 1000);
}

INSTANTIATE_TEST_SUITE_P(Forms, FuzzyGolden,
                         ::testing::Values(Table{"config/approach_ball.fll",
                                                 "tests/fuzzy/data/approach_golden.csv"},
                                           Table{"config/approach_strongest_learned.fll",
                                                 "tests/fuzzy/data/approach_strongest_golden.csv"}),
                         [](const ::testing::TestParamInfo<Table>& i) {
                           return i.index == 0 ? std::string("PapersForm")
                                               : std::string("StrongestRuleForm");
                         });

}  // namespace
}  // namespace quadfuzz::fuzzy
