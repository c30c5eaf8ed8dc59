// The benchmark's workload: the shipped approach-ball FLC and a fixed table of inputs drawn
// uniformly over each input's range (so every rule-firing pattern occurs as in use).
#pragma once

#include <fl/Headers.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::bench {

inline const char* kShippedFll = QF_SOURCE_DIR "/config/approach_ball.fll";

inline fuzzy::FlcSpec load_spec() {
  auto r = fuzzy::read_fll_file(kShippedFll);
  if (!r.spec) {
    for (const auto& e : r.errors)
      std::fprintf(stderr, "%s\n", e.c_str());
    std::exit(2);
  }
  return *r.spec;
}

inline std::vector<std::array<double, 3>> make_inputs(const fuzzy::FlcSpec& spec, size_t n) {
  std::mt19937_64 rng(42);
  std::vector<std::array<double, 3>> xs(n);
  for (auto& x : xs)
    for (size_t i = 0; i < 3; ++i)
      x[i] = std::uniform_real_distribution<double>(spec.inputs[i].min, spec.inputs[i].max)(rng);
  return xs;
}

template <class S>
std::vector<std::array<S, 3>> convert(const std::vector<std::array<double, 3>>& xs) {
  std::vector<std::array<S, 3>> out(xs.size());
  for (size_t k = 0; k < xs.size(); ++k)
    for (size_t i = 0; i < 3; ++i)
      out[k][i] = fuzzy::ScalarOps<S>::from_double(xs[k][i]);
  return out;
}

inline std::unique_ptr<fl::Engine> fuzzylite_engine(const fuzzy::FlcSpec& spec) {
  fl::fuzzylite::setMachEps(0.0);
  fl::FllImporter importer;
  return std::unique_ptr<fl::Engine>(importer.fromString(fuzzy::write_fll(spec)));
}

}  // namespace quadfuzz::bench
