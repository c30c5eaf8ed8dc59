// Writes the golden table of golden.hpp to stdout: every breakpoint of every set (and one
// LSB either side) with the other inputs near mid-range, then 1000 uniform random triples over
// each input's range widened by 10 % (so clamping is exercised). Run on the host after a
// deliberate change of the engine or of the FLL:
//   build/default/tests/make_fuzzy_golden config/approach_ball.fll >
//   tests/fuzzy/data/approach_golden.csv
//   build/default/tests/make_fuzzy_golden config/approach_strongest_learned.fll >
//   tests/fuzzy/data/approach_strongest_golden.csv
#include <cstdio>
#include <random>
#include <set>

#include "golden.hpp"

using namespace quadfuzz::fuzzy;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzzy_golden FLL > TABLE.csv\n");
    return 2;
  }
  std::string error;
  const auto e = golden::engines(argv[1], &error);
  if (!e) {
    std::fprintf(stderr, "make_fuzzy_golden: %s\n", error.c_str());
    return 2;
  }
  const FllResult spec = read_fll_file(argv[1]);
  const auto& inputs = spec.spec->inputs;
  std::printf("# %s: golden.hpp's line per input triple; written by make_fuzzy_golden\n", argv[1]);
  std::vector<golden::Raw3> rows;
  // Breakpoints of input i (the others near their range's centre: centre + j + 1).
  for (size_t i = 0; i < 3; ++i) {
    std::set<int32_t> points;
    for (const FuzzySet& s : inputs[i].sets)
      for (double p : {s.shape.a, s.shape.b, s.shape.c, s.shape.d})
        for (int32_t off : {-1, 0, 1})
          points.insert(Fixed::from_double(p).raw() + off);
    for (int32_t p : points) {
      golden::Raw3 r;
      for (size_t j = 0; j < 3; ++j)
        r[j] = Fixed::from_double((inputs[j].min + inputs[j].max) / 2 + 1.0 * (j + 1)).raw();
      r[i] = p;
      rows.push_back(r);
    }
  }
  std::mt19937 rng(2026);  // mt19937's sequence is fixed by the standard
  for (int n = 0; n < 1000; ++n) {
    golden::Raw3 r;
    for (size_t j = 0; j < 3; ++j) {
      const double w = inputs[j].max - inputs[j].min;
      const auto lo = Fixed::from_double(inputs[j].min - 0.1 * w).raw();
      const auto hi = Fixed::from_double(inputs[j].max + 0.1 * w).raw();
      r[j] =
          static_cast<int32_t>(lo + static_cast<int64_t>(rng() % static_cast<uint32_t>(hi - lo)));
    }
    rows.push_back(r);
  }
  for (const auto& r : rows)
    std::printf("%s\n", golden::line(*e, r).c_str());
  return 0;
}
