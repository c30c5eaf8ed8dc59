// The fuzzy logic controller (docs/architecture.md §1): N inputs x up to K trapezoid sets each, a
// complete rule table, Mamdani min (or algebraic product) firing, centre of area over
// singleton outputs, o = sum(alpha_i c_i) / sum(alpha_i) -- or the strongest rule's
// command (Decoding in spec.hpp).
//
// Scalar-generic: explicitly instantiated for double, float and Fixed (Q16.16) in
// src/fuzzy/flc.cpp for the shapes in kSupportedShapes. Storage is fixed-size (sized by
// N and K); infer() is noexcept, allocation-free and evaluates each membership once, then
// visits only the rules whose sets are all active.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/scalar.hpp"
#include "quadfuzz/fuzzy/spec.hpp"

namespace quadfuzz::fuzzy {

constexpr int ipow(int base, int exp) {
  return exp == 0 ? 1 : base * ipow(base, exp - 1);
}

enum class InferenceStatus : uint8_t {
  kOk,           // at least one rule fired: output and command are valid
  kNoRuleFired,  // sum of firing strengths is 0: no output, no command
  kFault,        // an input was NaN: no output, no command
};

const char* to_string(InferenceStatus s) noexcept;

/// One inference's answer. The fired_* arrays list the rules with non-zero strength in
/// ascending rule order (their first num_fired entries are meaningful).
template <class S, int MaxRules>
struct Inference {
  InferenceStatus status = InferenceStatus::kNoRuleFired;
  S output{};        // crisp output; zero unless status == kOk
  int command = -1;  // the command (an output singleton's index, see Decoding); -1 unless kOk
  S strength_sum{};  // sum of the firing strengths
  int num_fired = 0;
  std::array<uint16_t, MaxRules> fired_rule{};
  std::array<S, MaxRules> fired_strength{};

  bool ok() const noexcept { return status == InferenceStatus::kOk; }
  /// Firing strength of one rule (zero if it did not fire). O(num_fired).
  S strength(int rule) const noexcept {
    for (int i = 0; i < num_fired; ++i)
      if (fired_rule[static_cast<size_t>(i)] == rule) return fired_strength[static_cast<size_t>(i)];
    return S{};
  }
};

template <class S, int N, int K>
class Flc {
 public:
  static_assert(N >= 1 && K >= 1, "an FLC needs inputs and sets");
  static constexpr int kInputs = N;
  static constexpr int kMaxSets = K;
  static constexpr int kMaxRules = ipow(K, N);
  static constexpr int kMaxOutputs = 16;
  static_assert(kMaxRules <= 32767, "rule indices are 16-bit; a Q16.16 sum of strengths fits");
  using Scalar = S;
  using Ops = ScalarOps<S>;
  using Result = Inference<S, kMaxRules>;
  using Inputs = std::array<S, N>;

  /// Builds from a spec; on failure returns nullopt and appends every reason to *errors
  /// (validate()'s errors, a shape that does not fit N/K, values outside the scalar's range).
  static std::optional<Flc> build(const FlcSpec& spec, std::vector<std::string>* errors);
  /// True if a spec of this shape fits this instantiation.
  static bool fits(const FlcSpec& spec);

  /// One inference. NaN in any input: kFault. Otherwise inputs are clamped to their ranges
  /// if the spec says so, and memberships follow the trapezoid definition (spec.hpp).
  void infer(const Inputs& x, Result& out) const noexcept;
  Result infer(const Inputs& x) const noexcept {
    Result r;
    infer(x, r);
    return r;
  }
  /// Converts double inputs first (NaN is a fault for every scalar type, ±inf saturates).
  void infer_double(const std::array<double, N>& x, Result& out) const noexcept;

  /// Membership of input i's set k at x (clamping as infer() does), for inspection.
  S membership(int input, int set, S x) const noexcept;

  int num_sets(int input) const noexcept { return n_sets_[static_cast<size_t>(input)]; }
  int num_rules() const noexcept { return n_rules_; }
  int num_outputs() const noexcept { return n_outputs_; }
  Decoding decoding() const noexcept { return decoding_; }
  S singleton(int m) const noexcept { return singleton_[static_cast<size_t>(m)]; }
  int consequent(int rule) const noexcept { return consequent_[static_cast<size_t>(rule)]; }
  /// Index of the singleton nearest to o: the one whose cell, bounded by the midpoints
  /// between neighbouring singletons (computed once, in S), contains o; at a midpoint the
  /// lower index wins. (Equal to the nearest by |o - c| up to the rounding of a midpoint.)
  int nearest_output(S o) const noexcept;

 private:
  struct Set {
    S a{}, b{}, c{}, d{};
    typename Ops::Slope rise{}, fall{};  // reciprocal widths of a->b and c->d
  };
  /// Fills out and returns true if some rule fired; leaves out's header alone otherwise.
  template <Conjunction C>
  bool infer_impl(const Inputs& x, Result& out) const noexcept;
  S eval(const Set& s, S x) const noexcept;

  // Inputs with fewer than K sets are padded with sets that never fire (a > d), so that
  // every loop over sets has the compile-time trip count K.
  std::array<std::array<Set, K>, N> sets_{};
  std::array<S, N> lo_{}, hi_{};
  std::array<int8_t, N> n_sets_{};
  std::array<std::array<int, K>, N> set_offset_{};  // set index * the input's rule stride
  std::array<uint8_t, kMaxRules> consequent_{};
  std::array<S, kMaxOutputs> singleton_{};
  // Singletons in ascending value (their indices), the midpoints between neighbours padded
  // with the largest value, and which side a midpoint itself belongs to: nearest_output()
  // binary-searches these.
  std::array<uint8_t, kMaxOutputs> sorted_index_{};
  std::array<S, kMaxOutputs> midpoint_{};
  std::array<bool, kMaxOutputs> midpoint_goes_up_{};
  int n_rules_ = 0;
  int n_outputs_ = 0;
  Conjunction conjunction_ = Conjunction::kMinimum;
  Decoding decoding_ = Decoding::kCentreOfArea;
  bool clamp_ = false;
};

/// The paper's approach-ball FLC: three inputs of three sets.
template <class S>
using ApproachFlc = Flc<S, 3, 3>;

// The instantiated shapes (inputs, max sets per input), each for double, float and Fixed.
// Others fail to link: add them to src/fuzzy/flc.cpp.
#define QF_FLC_SHAPES(X) X(3, 3) X(1, 7) X(2, 7) X(3, 7) X(4, 5)
#define QF_FLC_EXTERN(N, K)                \
  extern template class Flc<double, N, K>; \
  extern template class Flc<float, N, K>;  \
  extern template class Flc<Fixed, N, K>;
QF_FLC_SHAPES(QF_FLC_EXTERN)
#undef QF_FLC_EXTERN

}  // namespace quadfuzz::fuzzy
