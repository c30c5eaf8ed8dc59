// The shared TOML reader: each kind of key reads, converts its unit and names its errors.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::config {
namespace {

enum class Colour { kRed, kBlue };

struct Fields {
  double length_m = 1, angle_rad = 0, gain = 0.5;
  std::optional<double> offset_rad;
  int count = 3;
  uint64_t seed = 7;
  std::string file;
  Colour colour = Colour::kRed;
  double inner = 0;
};

Schema schema(Fields& f) {
  Schema s;
  s.number("length_mm", f.length_m, 0, 5000, "mm", 1e-3)
      .degrees("angle_deg", f.angle_rad, -180, 180)
      .number("gain", f.gain, 0, 1)
      .degrees("offset_deg", f.offset_rad, -90, 90)
      .integer("count", f.count, 1, 10)
      .integer("seed", f.seed, 0, INT64_MAX)
      .path("file", f.file, "/base/dir")
      .choice("colour", f.colour, {{"red", Colour::kRed}, {"blue", Colour::kBlue}})
      .table("sub", Schema().number("inner", f.inner, -1, 1));
  return s;
}

std::vector<std::string> read(const std::string& text, Fields& f) {
  return read_toml(text, "f.toml", schema(f));
}

TEST(TomlReader, EachKindOfKeyReadsInTheCodesUnits) {
  Fields f;
  const auto e = read(
      "length_mm = 250\nangle_deg = 90\noffset_deg = -45.0\ncount = 4\nseed = 12345678901\n"
      "file = \"../x.fll\"\ncolour = \"blue\"\n[sub]\ninner = -0.5\n",
      f);
  ASSERT_TRUE(e.empty()) << e[0];
  EXPECT_DOUBLE_EQ(f.length_m, 0.25);
  EXPECT_DOUBLE_EQ(f.angle_rad, M_PI / 2);
  ASSERT_TRUE(f.offset_rad);
  EXPECT_DOUBLE_EQ(*f.offset_rad, -M_PI / 4);
  EXPECT_EQ(f.count, 4);
  EXPECT_EQ(f.seed, 12345678901u);
  EXPECT_EQ(f.file, "/base/x.fll");
  EXPECT_EQ(f.colour, Colour::kBlue);
  EXPECT_DOUBLE_EQ(f.inner, -0.5);
  EXPECT_DOUBLE_EQ(f.gain, 0.5);  // not named: kept
}

TEST(TomlReader, AnAbsentKeyKeepsTheFieldAndAnOptionalStaysUnset) {
  Fields f;
  f.count = 9;
  ASSERT_TRUE(read("gain = 1\n", f).empty());
  EXPECT_EQ(f.count, 9);
  EXPECT_FALSE(f.offset_rad);
  EXPECT_DOUBLE_EQ(f.gain, 1.0);
}

TEST(TomlReader, EveryErrorNamesTheLineTheKeyAndWhatWasExpected) {
  Fields f;
  const auto e = read(
      "length_mm = -1\ncount = 2.5\ncolour = \"green\"\nfile = 3\nlenght_mm = 2\n"
      "[sub]\ninner = 2\nouter = 1\n",
      f);
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[0],
            "f.toml:5: lenght_mm: unknown key (expected one of length_mm, angle_deg, gain, "
            "offset_deg, count, seed, file, colour, sub)");
  EXPECT_EQ(e[1], "f.toml:1: length_mm: expected a number in [0, 5000] mm");
  EXPECT_EQ(e[2], "f.toml:2: count: expected an integer in [1, 10]");
  EXPECT_EQ(e[3], "f.toml:4: file: expected a path (string)");
  EXPECT_EQ(e[4], "f.toml:3: colour: expected \"red\" or \"blue\"");
  EXPECT_EQ(e[5], "f.toml:8: sub.outer: unknown key (expected one of inner)");
  EXPECT_EQ(e[6], "f.toml:7: sub.inner: expected a number in [-1, 1]");
  EXPECT_DOUBLE_EQ(f.length_m, 1.0);  // a bad value leaves the field as it was
  EXPECT_EQ(f.count, 3);
}

TEST(TomlReader, ATableWhereANumberBelongsAndANumberWhereATableBelong) {
  Fields f;
  EXPECT_EQ(read("sub = 1\n", f).at(0), "f.toml:1: sub: expected a table ([sub])");
  EXPECT_EQ(read("[gain]\nx = 1\n", f).at(0), "f.toml:1: gain: expected a number in [0, 1]");
  EXPECT_EQ(read("gain = nan\n", f).at(0), "f.toml:1: gain: expected a number in [0, 1]");
}

TEST(TomlReader, ASyntaxErrorNamesItsLine) {
  Fields f;
  const auto e = read("gain = 1\n[sub\n", f);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("f.toml:2: ", 0), 0u) << e[0];
}

TEST(TomlReader, KeysListsEveryDottedName) {
  Fields f;
  const auto k = schema(f).keys();
  ASSERT_EQ(k.size(), 10u);
  EXPECT_EQ(k.front(), "length_mm");
  EXPECT_EQ(k[8], "sub");
  EXPECT_EQ(k[9], "sub.inner");
}

TEST(TomlReader, AFileThatCannotBeReadIsNamed) {
  std::vector<std::string> e;
  EXPECT_FALSE(read_text_file("/nonexistent/robot.toml", e));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "/nonexistent/robot.toml: cannot open for reading");
}

}  // namespace
}  // namespace quadfuzz::config
