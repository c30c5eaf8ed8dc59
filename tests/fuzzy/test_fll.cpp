// FLL import/export: round trip to an identical spec and engine, the shipped file, and a
// set of malformed files each rejected with its expected line and reason.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/fll.hpp"
#include "test_specs.hpp"

namespace quadfuzz::fuzzy {
namespace {

const std::string kData = std::string(QF_SOURCE_DIR) + "/tests/fuzzy/data/";

TEST(Fll, ShippedFileLoads) {
  auto r = read_fll_file(std::string(QF_SOURCE_DIR) + "/config/approach_ball.fll");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_TRUE(r.spec);
  EXPECT_EQ(r.spec->name, "approach_ball");
  ASSERT_EQ(r.spec->inputs.size(), 3u);
  EXPECT_EQ(r.spec->inputs[0].name, "theta");
  EXPECT_EQ(r.spec->inputs[1].name, "size");
  EXPECT_EQ(r.spec->inputs[2].name, "alpha");
  EXPECT_EQ(r.spec->inputs[0].sets[1].shape, (Trapezoid{-25, 0, 0, 25}));  // a Triangle
  EXPECT_EQ(r.spec->rule_count(), 27);
  EXPECT_EQ(r.spec->outputs.size(), 7u);
  EXPECT_TRUE(r.spec->clamp_inputs);
  EXPECT_TRUE(ApproachFlc<Fixed>::build(*r.spec, nullptr));
}

// export -> import gives the identical spec, and engines built from both agree bit for bit.
TEST(Fll, RoundTripIsIdentity) {
  std::mt19937_64 rng(7);
  std::vector<FlcSpec> specs = {test::hand_spec()};
  while (specs.size() < 20) {
    FlcSpec s = test::random_spec(rng, specs.size() % 2 == 0);
    if (specs.size() % 3 == 0) s.decoding = Decoding::kStrongestRule;  // `activation: Highest 1`
    if (validate(s).empty()) specs.push_back(s);
  }
  for (const auto& spec : specs) {
    const std::string text = write_fll(spec);
    auto back = parse_fll(text, "roundtrip");
    ASSERT_TRUE(back.spec) << back.errors[0] << "\n" << text;
    EXPECT_EQ(*back.spec, spec) << text;
    EXPECT_EQ(write_fll(*back.spec), text);
    auto a = ApproachFlc<double>::build(spec, nullptr);
    auto b = ApproachFlc<double>::build(*back.spec, nullptr);
    ASSERT_TRUE(a && b);
    std::uniform_real_distribution<double> u(-200, 200);
    for (int n = 0; n < 500; ++n) {
      const std::array<double, 3> x = {u(rng), u(rng) * 0.3 + 60, u(rng)};
      ApproachFlc<double>::Result ra, rb;
      a->infer_double(x, ra);
      b->infer_double(x, rb);
      ASSERT_EQ(ra.status, rb.status);
      ASSERT_EQ(ra.output, rb.output);
      ASSERT_EQ(ra.command, rb.command);
    }
  }
}

struct Malformed {
  std::string file;
  int line;
  std::string reason;
};

std::vector<Malformed> malformed_cases() {
  std::ifstream f(kData + "malformed_expected.txt");
  std::vector<Malformed> cases;
  std::string row;
  while (std::getline(f, row)) {
    if (row.empty() || row[0] == '#') continue;
    const size_t p1 = row.find('|'), p2 = row.find('|', p1 + 1);
    cases.push_back(
        {row.substr(0, p1), std::stoi(row.substr(p1 + 1, p2 - p1 - 1)), row.substr(p2 + 1)});
  }
  return cases;
}

// Found by fuzzing (tests/fuzz/corpus/fuzz_fll): a file without its optional Engine: line
// was accepted but written back as "Engine: " with no name, which the reader refuses.
TEST(Fll, ANamelessEngineWritesBackToAFileThatReads) {
  FlcSpec spec = test::hand_spec();
  spec.name.clear();
  const std::string text = write_fll(spec);
  EXPECT_EQ(text.find("Engine:"), std::string::npos);
  const auto back = parse_fll(text, "nameless");
  ASSERT_TRUE(back.spec) << back.errors[0];
  EXPECT_EQ(*back.spec, spec);
}

TEST(Fll, EachMalformedFileGivesItsExpectedError) {
  const auto cases = malformed_cases();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& c : cases) {
    const std::string path = kData + c.file;
    auto r = read_fll_file(path);
    EXPECT_FALSE(r.spec) << c.file << " was accepted";
    const std::string prefix = path + ":" + std::to_string(c.line) + ": ";
    bool found = false;
    for (const auto& e : r.errors)
      found = found || (e.rfind(prefix, 0) == 0 && e.find(c.reason) != std::string::npos);
    std::string all;
    for (const auto& e : r.errors)
      all += "\n  " + e;
    EXPECT_TRUE(found) << c.file << ": expected '" << prefix << "..." << c.reason << "', got"
                       << all;
  }
}

TEST(Fll, TheStrongestRuleFormLoads) {
  auto r = read_fll_file(std::string(QF_SOURCE_DIR) + "/config/approach_strongest.fll");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_TRUE(r.spec);
  EXPECT_EQ(r.spec->decoding, Decoding::kStrongestRule);
  EXPECT_EQ(r.spec->outputs.size(), 9u);  // every one-step command, the side steps too
  EXPECT_EQ(r.spec->rule_count(), 27);
  EXPECT_NE(write_fll(*r.spec).find("activation: Highest 1\n"), std::string::npos);
  EXPECT_EQ(*parse_fll(write_fll(*r.spec), "again").spec, *r.spec);
}

TEST(Fll, UnreadableFileIsNamed) {
  auto r = read_fll_file("/nonexistent/x.fll");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "/nonexistent/x.fll: cannot open for reading");
}

TEST(Fll, TriangleAndTrapezoidWithHeightOneAreAccepted) {
  std::string text = write_fll(test::hand_spec());
  const std::string from = "term: Middle Trapezoid 10 22 30 45";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "term: Middle Trapezoid 10 22 30 45 1.0");
  auto r = parse_fll(text, "height");
  ASSERT_TRUE(r.spec) << r.errors[0];
  EXPECT_EQ(*r.spec, test::hand_spec());
  text.replace(text.find("45 1.0"), 6, "45 0.5");
  r = parse_fll(text, "height");
  ASSERT_FALSE(r.spec);
}

}  // namespace
}  // namespace quadfuzz::fuzzy

namespace quadfuzz::fuzzy {
namespace {
// tests/fuzzy/data/hand.fll (used by the CLI tests) is hand_spec().
TEST(Fll, HandFileIsHandSpec) {
  auto r = read_fll_file(kData + "hand.fll");
  ASSERT_TRUE(r.spec) << r.errors[0];
  EXPECT_EQ(*r.spec, test::hand_spec());
}
}  // namespace
}  // namespace quadfuzz::fuzzy
