// FLC specs shared by the fuzzy tests.
#pragma once

#include <random>

#include "quadfuzz/fuzzy/spec.hpp"

namespace quadfuzz::fuzzy::test {

// The paper's shape with round numbers, for hand-computed cases (see test_flc_hand.cpp).
//   theta [-90, 90]:  Right(-90 -90 -25 0)  Zero(-25 0 0 25)   Left(0 25 90 90)
//   size  [0, 120]:   Small(0 0 10 22)      Middle(10 22 30 45) Large(30 45 120 120)
//   alpha [-180,180]: Right(-180 -180 -40 0) Zero(-40 0 0 40)  Left(0 40 180 180)
//   singletons MF=0 LF=1 RF=-1 LT=2 RT=-2 BACKWARD=4 STOP=3
//   rules: theta Right -> RF (RT if Large); Left -> LF (LT if Large); Zero: Small -> MF,
//          Middle -> RF/MF/LF by alpha Right/Zero/Left, Large -> RT/STOP/LT by alpha.
inline FlcSpec hand_spec() {
  FlcSpec s;
  s.name = "hand";
  s.inputs = {
      {"theta",
       -90,
       90,
       {{"Right", {-90, -90, -25, 0}}, {"Zero", {-25, 0, 0, 25}}, {"Left", {0, 25, 90, 90}}}},
      {"size",
       0,
       120,
       {{"Small", {0, 0, 10, 22}}, {"Middle", {10, 22, 30, 45}}, {"Large", {30, 45, 120, 120}}}},
      {"alpha",
       -180,
       180,
       {{"Right", {-180, -180, -40, 0}}, {"Zero", {-40, 0, 0, 40}}, {"Left", {0, 40, 180, 180}}}},
  };
  s.output_name = "command";
  s.output_min = -2;
  s.output_max = 4;
  s.outputs = {{"MF", 0},  {"LF", 1},       {"RF", -1}, {"LT", 2},
               {"RT", -2}, {"BACKWARD", 4}, {"STOP", 3}};
  enum { MF, LF, RF, LT, RT, BACKWARD, STOP };
  s.rules.resize(27);
  for (int t = 0; t < 3; ++t)
    for (int z = 0; z < 3; ++z)
      for (int a = 0; a < 3; ++a) {
        int c = MF;
        if (t == 0) c = z == 2 ? RT : RF;
        if (t == 2) c = z == 2 ? LT : LF;
        if (t == 1 && z == 1) c = a == 0 ? RF : (a == 1 ? MF : LF);
        if (t == 1 && z == 2) c = a == 0 ? RT : (a == 1 ? STOP : LT);
        s.rules[static_cast<size_t>(t * 9 + z * 3 + a)] = c;
      }
  return s;
}

// A random valid spec of the paper's shape (3 inputs x 3 sets, 7 singletons): sorted random
// vertices, supports that meet the range (some extend beyond it), some triangles and
// shoulders, gaps between sets so that "no rule fired" happens, a random rule table.
inline FlcSpec random_spec(std::mt19937_64& rng, bool clamp) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  FlcSpec s = hand_spec();
  s.name = "random";
  s.clamp_inputs = clamp;
  s.conjunction = u01(rng) < 0.5 ? Conjunction::kMinimum : Conjunction::kProduct;
  for (auto& in : s.inputs) {
    const double lo = in.min, hi = in.max, span = hi - lo;
    for (size_t k = 0; k < in.sets.size(); ++k) {
      // set k lives mostly in the k-th third of the range, spilling into its neighbours
      const double base = lo + span * (static_cast<double>(k) / 3.0 - 0.1);
      double v[4];
      for (double& x : v)
        x = base + u01(rng) * span * 0.55;
      std::sort(v, v + 4);
      if (u01(rng) < 0.2) v[2] = v[1];                                 // triangle
      if (k == 0 && u01(rng) < 0.5) v[0] = v[1] = std::min(v[1], lo);  // left shoulder
      if (k == 2 && u01(rng) < 0.5) v[2] = v[3] = std::max(v[2], hi);  // right shoulder
      in.sets[k].shape = {v[0], v[1], v[2], v[3]};
    }
  }
  std::uniform_int_distribution<int> pick(0, 6);
  for (int& r : s.rules)
    r = pick(rng);
  for (size_t m = 0; m < s.outputs.size(); ++m)
    s.outputs[m].value = -3.0 + static_cast<double>(m) + 0.9 * u01(rng);  // distinct
  return s;
}

}  // namespace quadfuzz::fuzzy::test
