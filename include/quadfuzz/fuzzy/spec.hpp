// The definition of a fuzzy logic controller as data: what an FLL file holds and what the
// learners edit. Values are doubles in the FLC's own units (deg, px); an Flc<Scalar, ...>
// is built from a spec that passes validate().
//
// Shape (docs/architecture.md §1): N input variables, each with a range and trapezoid sets
// (a, b, c, d), a <= b <= c <= d; a complete rule table with one consequent per cell
// (row-major: the last input varies fastest); singleton outputs, one per command.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace quadfuzz::fuzzy {

/// Membership of a trapezoid (a, b, c, d), eq. (1) of the paper, exactly:
///   x < a or x > d      -> 0
///   a <= x < b          -> (x - a) / (b - a)      (never reached when a == b)
///   b <= x <= c         -> 1
///   c < x <= d          -> (d - x) / (d - c)      (never reached when c == d)
/// Shoulders therefore are steps: with a == b the membership jumps from 0 (x < a) to 1 at
/// x == a; with c == d it is 1 up to and including x == d and 0 beyond. A shoulder set
/// placed at a range edge gives 0 for inputs past the edge unless the FLC clamps inputs to
/// the range (FlcSpec::clamp_inputs, FLL `lock-range: true`). NaN is not an input here: the
/// engine reports it as a fault before evaluating any set.
struct Trapezoid {
  double a = 0, b = 0, c = 0, d = 0;
  friend bool operator==(const Trapezoid&, const Trapezoid&) = default;
};

struct FuzzySet {
  std::string name;
  Trapezoid shape;
  friend bool operator==(const FuzzySet&, const FuzzySet&) = default;
};

struct InputVariable {
  std::string name;
  double min = 0, max = 0;  // the variable's range, in its own unit
  std::vector<FuzzySet> sets;
  friend bool operator==(const InputVariable&, const InputVariable&) = default;
};

struct Singleton {
  std::string name;  // e.g. the command it stands for: MF, LF, ...
  double value = 0;
  friend bool operator==(const Singleton&, const Singleton&) = default;
};

enum class Conjunction : uint8_t { kMinimum, kProduct };

/// How the fired rules become one command.
///   kCentreOfArea   the paper's eq. (4): o = sum(alpha_i c_i) / sum(alpha_i), and the
///                   command is the singleton nearest to o (singletons on one axis: the
///                   average of LT and RT is MF). FLL `activation: General`.
///   kStrongestRule  the consequent of the rule that fires strongest (Mamdani max
///                   aggregation over each command's rules, then the command of the largest
///                   membership): the rule at every input's strongest set (of an input's
///                   equal strongest sets, the first), which no other rule outfires under
///                   min or product. The crisp output is that command's singleton, whose
///                   value then only names it. FLL `activation: Highest 1` (fuzzylite's: only
///                   the strongest rule fires; where several fire equally it may take
///                   another of them). The decision is piecewise constant: a crisp table
///                   over the sets' crossover points, which the GA moves.
enum class Decoding : uint8_t { kCentreOfArea, kStrongestRule };

struct FlcSpec {
  std::string name;  // engine name
  std::vector<InputVariable> inputs;
  std::string output_name;  // the output variable
  double output_min = 0, output_max = 0;
  std::vector<Singleton> outputs;
  /// rules[i] = index into outputs of rule i; size = product of the inputs' set counts.
  std::vector<int> rules;
  Conjunction conjunction = Conjunction::kMinimum;
  Decoding decoding = Decoding::kCentreOfArea;
  bool clamp_inputs = false;  // clamp each input to its variable's range before evaluation
  friend bool operator==(const FlcSpec&, const FlcSpec&) = default;

  /// Number of cells of the complete rule table.
  int rule_count() const;
  /// Rule index of a cell: set index per input, row-major.
  int rule_index(const std::vector<int>& set_per_input) const;
  /// Inverse of rule_index().
  std::vector<int> rule_cell(int rule) const;
};

/// One broken condition. message names the variable, the set and what was expected;
/// input/set/output/rule locate it (-1: not about one) so a file reader can add a line.
struct SpecError {
  std::string message;
  int input = -1, set = -1, output = -1, rule = -1;
};

/// Every broken condition (empty: valid). Checks: at least one input and set; finite
/// values; a <= b <= c <= d; min < max; every set's support [a, d] meets the range (it may
/// extend beyond it); unique names; distinct singletons; a complete rule table of valid
/// output indices.
std::vector<SpecError> validate(const FlcSpec& spec);

}  // namespace quadfuzz::fuzzy
