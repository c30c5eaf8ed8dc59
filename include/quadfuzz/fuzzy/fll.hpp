// FLL, fuzzylite's text format: import and export of the subset this engine represents.
// Host side only (parsing allocates); never on the real-time path.
//
// Accepted subset:
//   Engine: NAME                                   (description: lines are ignored)
//   InputVariable: NAME   enabled: true, range: MIN MAX, lock-range: true|false,
//                         term: NAME Trapezoid A B C D | term: NAME Triangle A B C
//   OutputVariable: NAME  enabled: true, range: MIN MAX, lock-range: false,
//                         aggregation: none, defuzzifier: WeightedAverage [TakagiSugeno|Automatic],
//                         default: nan, lock-previous: false, term: NAME Constant VALUE
//   RuleBlock: NAME       enabled: true, conjunction: Minimum|AlgebraicProduct,
//                         disjunction: any, implication: any, activation: General,
//                         rule: if X is A and Y is B ... then Z is C
// lock-range: true on an input means the engine clamps that input (all inputs must agree).
// Anything else -- other terms, hedges, `or`, rule weights, other defuzzifiers -- is
// rejected with its line number and the reason. Triangle a b c is read as the trapezoid
// (a, b, b, c); a trapezoid with b == c is written back as a Triangle.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadfuzz/fuzzy/spec.hpp"

namespace quadfuzz::fuzzy {

struct FllResult {
  std::optional<FlcSpec> spec;      // set only when errors is empty
  std::vector<std::string> errors;  // "SOURCE:LINE: reason" (or "SOURCE: reason")
};

/// Parses and validates FLL text; `source` names it in errors (usually the file path).
FllResult parse_fll(std::string_view text, const std::string& source);
/// Reads and parses a file; an unreadable file is an error naming it.
FllResult read_fll_file(const std::string& path);
/// FLL text for a valid spec; numbers in shortest round-trip form, so parse_fll of the
/// result gives back an identical spec.
std::string write_fll(const FlcSpec& spec);

}  // namespace quadfuzz::fuzzy
