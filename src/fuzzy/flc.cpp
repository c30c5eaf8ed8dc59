#include "quadfuzz/fuzzy/flc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadfuzz/core/check.hpp"

namespace quadfuzz::fuzzy {

const char* to_string(InferenceStatus s) noexcept {
  switch (s) {
    case InferenceStatus::kOk:
      return "ok";
    case InferenceStatus::kNoRuleFired:
      return "none";
    case InferenceStatus::kFault:
      return "fault";
  }
  return "?";
}

namespace {

// Values a scalar type can hold exactly enough for an FLC parameter.
template <class S>
bool representable(double v) {
  if constexpr (std::is_same_v<S, Fixed>) {
    return v >= Fixed::min().to_double() && v <= Fixed::max().to_double();
  } else {
    return std::fabs(v) <= static_cast<double>(std::numeric_limits<S>::max());
  }
}

}  // namespace

template <class S, int N, int K>
bool Flc<S, N, K>::fits(const FlcSpec& spec) {
  if (static_cast<int>(spec.inputs.size()) != N) return false;
  for (const auto& in : spec.inputs)
    if (in.sets.empty() || static_cast<int>(in.sets.size()) > K) return false;
  return !spec.outputs.empty() && static_cast<int>(spec.outputs.size()) <= kMaxOutputs;
}

template <class S, int N, int K>
std::optional<Flc<S, N, K>> Flc<S, N, K>::build(const FlcSpec& spec,
                                                std::vector<std::string>* errors) {
  std::vector<std::string> local;
  std::vector<std::string>& err = errors ? *errors : local;
  const size_t before = err.size();
  for (auto& e : validate(spec))
    err.push_back(std::move(e.message));
  if (err.size() != before) return std::nullopt;
  if (static_cast<int>(spec.inputs.size()) != N)
    err.push_back("FLC '" + spec.name + "': " + std::to_string(spec.inputs.size()) +
                  " inputs, this engine takes " + std::to_string(N));
  for (const auto& in : spec.inputs)
    if (static_cast<int>(in.sets.size()) > K)
      err.push_back("input '" + in.name + "': " + std::to_string(in.sets.size()) +
                    " sets, this engine takes at most " + std::to_string(K));
  if (static_cast<int>(spec.outputs.size()) > kMaxOutputs)
    err.push_back("output '" + spec.output_name + "': more than " + std::to_string(kMaxOutputs) +
                  " singletons");
  auto check_range = [&](double v, const std::string& where) {
    if (!representable<S>(v)) err.push_back(where + ": value out of the scalar type's range");
  };
  for (const auto& in : spec.inputs) {
    check_range(in.min, "input '" + in.name + "' min");
    check_range(in.max, "input '" + in.name + "' max");
    for (const auto& s : in.sets) {
      const std::string w = "input '" + in.name + "' set '" + s.name + "'";
      for (double v : {s.shape.a, s.shape.b, s.shape.c, s.shape.d})
        check_range(v, w);
    }
  }
  for (const auto& o : spec.outputs)
    check_range(o.value, "singleton '" + o.name + "'");
  if (err.size() != before) return std::nullopt;

  Flc f;
  // Padding sets never fire: x < a or x > d holds for every x (±inf, or the fixed-point ends).
  const double never_lo = std::is_same_v<S, Fixed> ? Fixed::max().to_double() : HUGE_VAL;
  const double never_hi = std::is_same_v<S, Fixed> ? Fixed::min().to_double() : -HUGE_VAL;
  for (auto& row : f.sets_)
    for (auto& s : row) {
      s.a = s.b = s.c = Ops::from_double(never_lo);
      s.d = Ops::from_double(never_hi);
    }
  int stride = 1;
  for (int i = N - 1; i >= 0; --i) {
    const auto& in = spec.inputs[static_cast<size_t>(i)];
    const auto ii = static_cast<size_t>(i);
    f.n_sets_[ii] = static_cast<int8_t>(in.sets.size());
    for (int k = 0; k < K; ++k)
      f.set_offset_[ii][static_cast<size_t>(k)] = k * stride;
    stride *= static_cast<int>(in.sets.size());
    f.lo_[ii] = Ops::from_double(in.min);
    f.hi_[ii] = Ops::from_double(in.max);
    for (size_t k = 0; k < in.sets.size(); ++k) {
      const Trapezoid& t = in.sets[k].shape;
      Set& s = f.sets_[ii][k];
      s.a = Ops::from_double(t.a);
      s.b = Ops::from_double(t.b);
      s.c = Ops::from_double(t.c);
      s.d = Ops::from_double(t.d);
      s.rise = Ops::slope(s.a, s.b);
      s.fall = Ops::slope(s.c, s.d);
    }
  }
  f.n_rules_ = stride;
  for (int r = 0; r < f.n_rules_; ++r)
    f.consequent_[static_cast<size_t>(r)] =
        static_cast<uint8_t>(spec.rules[static_cast<size_t>(r)]);
  f.n_outputs_ = static_cast<int>(spec.outputs.size());
  for (int m = 0; m < f.n_outputs_; ++m) {
    f.singleton_[static_cast<size_t>(m)] =
        Ops::from_double(spec.outputs[static_cast<size_t>(m)].value);
    f.sorted_index_[static_cast<size_t>(m)] = static_cast<uint8_t>(m);
  }
  std::stable_sort(f.sorted_index_.begin(), f.sorted_index_.begin() + f.n_outputs_,
                   [&](uint8_t l, uint8_t r) { return f.singleton_[l] < f.singleton_[r]; });
  const S largest =
      Ops::from_double(std::is_same_v<S, Fixed> ? Fixed::max().to_double() : HUGE_VAL);
  f.midpoint_.fill(largest);
  for (int m = 0; m + 1 < f.n_outputs_; ++m) {
    const int lo = f.sorted_index_[static_cast<size_t>(m)];
    const int hi = f.sorted_index_[static_cast<size_t>(m + 1)];
    const double mid = 0.5 * (spec.outputs[static_cast<size_t>(lo)].value +
                              spec.outputs[static_cast<size_t>(hi)].value);
    f.midpoint_[static_cast<size_t>(m)] = Ops::from_double(mid);
    f.midpoint_goes_up_[static_cast<size_t>(m)] = hi < lo;
  }
  f.conjunction_ = spec.conjunction;
  f.decoding_ = spec.decoding;
  f.clamp_ = spec.clamp_inputs;
  return f;
}

template <class S, int N, int K>
[[gnu::always_inline]] inline S Flc<S, N, K>::eval(const Set& s, S x) const noexcept {
  if (x < s.a || x > s.d) return Ops::zero();
  if (x < s.b) return Ops::ramp(x, s.a, s.rise);
  if (x <= s.c) return Ops::one();
  return Ops::ramp(s.d, x, s.fall);
}

template <class S, int N, int K>
S Flc<S, N, K>::membership(int input, int set, S x) const noexcept {
  const auto i = static_cast<size_t>(input);
  if (clamp_) x = std::clamp(x, lo_[i], hi_[i]);
  return eval(sets_[i][static_cast<size_t>(set)], x);
}

template <class S, int N, int K>
int Flc<S, N, K>::nearest_output(S o) const noexcept {
  // j = number of midpoints below o (branch-free binary search over the padded array).
  static_assert(kMaxOutputs == 16, "the search below covers 16 midpoints");
  size_t j = 0;
  j += midpoint_[j + 7] < o ? 8 : 0;
  j += midpoint_[j + 3] < o ? 4 : 0;
  j += midpoint_[j + 1] < o ? 2 : 0;
  j += midpoint_[j] < o ? 1 : 0;
  if (midpoint_[j] == o && midpoint_goes_up_[j] && static_cast<int>(j) + 1 < n_outputs_) ++j;
  return sorted_index_[j];
}

namespace {

// The active sets of every input, then a nested walk over their combinations: the rules
// visited are exactly those whose sets are all active, in ascending rule order.
template <class S, int N, int K>
struct ActiveSets {
  std::array<std::array<S, K>, N> mu;
  std::array<std::array<int, K>, N> offset;  // set index * stride
  std::array<int, N> count;
};

template <Conjunction C, class Ops, class S>
inline S combine(S alpha, S mu) noexcept {
  if constexpr (C == Conjunction::kMinimum) {
    return mu < alpha ? mu : alpha;
  } else {
    return Ops::mul(alpha, mu);
  }
}

// One level of the walk over the active sets' cells. Small shapes (at most 27 cells, as the
// approach FLC's 3 x 3 x 3) are unrolled in full, every cell straight-line code; larger ones
// keep their loops: fully unrolled, a 4-input 5-set FLC is 625 copies of the rule's body
// (most of a megabyte of text per scalar type, minutes to compile) for about 15 % fewer
// instructions per inference (tools/bench-callgrind fuzzy).
template <int I, Conjunction C, class Ops, class S, int N, int K, class Emit>
[[gnu::always_inline]] inline void visit(const ActiveSets<S, N, K>& act, S alpha, int rule, int j,
                                         Emit& emit) noexcept;

template <int I, Conjunction C, class Ops, class S, int N, int K, class Emit>
[[gnu::always_inline]] inline void walk(const ActiveSets<S, N, K>& act, S alpha, int rule,
                                        Emit& emit) noexcept {
  const int count = act.count[I];
  if constexpr (ipow(K, N) <= 27) {
#pragma GCC unroll 8
    for (int j = 0; j < K; ++j) {  // unrolled: at most K active sets
      if (j >= count) break;
      visit<I, C, Ops>(act, alpha, rule, j, emit);
    }
  } else {
    for (int j = 0; j < count; ++j)
      visit<I, C, Ops>(act, alpha, rule, j, emit);
  }
}

template <int I, Conjunction C, class Ops, class S, int N, int K, class Emit>
inline void visit(const ActiveSets<S, N, K>& act, S alpha, int rule, int j, Emit& emit) noexcept {
  const S a = (I == 0) ? act.mu[I][static_cast<size_t>(j)]
                       : combine<C, Ops>(alpha, act.mu[I][static_cast<size_t>(j)]);
  const int r = rule + act.offset[I][static_cast<size_t>(j)];
  if constexpr (I + 1 < N) {
    walk<I + 1, C, Ops>(act, a, r, emit);
  } else {
    emit(r, a);
  }
}

}  // namespace

template <class S, int N, int K>
template <Conjunction C>
bool Flc<S, N, K>::infer_impl(const Inputs& x, Result& out) const noexcept {
  ActiveSets<S, N, K> act;
#pragma GCC unroll 8
  for (size_t i = 0; i < static_cast<size_t>(N); ++i) {
    S xi = x[i];
    if (clamp_) {  // written so that NaN stays NaN (both comparisons are false)
      xi = xi < lo_[i] ? lo_[i] : xi;
      xi = xi > hi_[i] ? hi_[i] : xi;
    }
    int n = 0;
#pragma GCC unroll 8
    for (int k = 0; k < K; ++k) {  // K: padded, so the loop unrolls
      const S m = eval(sets_[i][static_cast<size_t>(k)], xi);
      if (m > Ops::zero()) {
        act.mu[i][static_cast<size_t>(n)] = m;
        act.offset[i][static_cast<size_t>(n)] = set_offset_[i][static_cast<size_t>(k)];
        ++n;
      }
    }
    act.count[i] = n;
    if (n == 0) return false;
  }
  typename Ops::Acc sum_w{}, sum_wc{};
  int fired = 0;
  auto emit = [&](int rule, S alpha) noexcept {
    if constexpr (C == Conjunction::kProduct) {
      if (!(alpha > Ops::zero())) return;  // a product can round (or underflow) to zero
    }
    QF_ASSERT(rule >= 0 && rule < kMaxRules && fired < kMaxRules);
    QF_ASSERT(consequent_[static_cast<size_t>(rule)] < kMaxOutputs);
    Ops::accumulate(sum_w, sum_wc, alpha, singleton_[consequent_[static_cast<size_t>(rule)]]);
    out.fired_rule[static_cast<size_t>(fired)] = static_cast<uint16_t>(rule);
    out.fired_strength[static_cast<size_t>(fired)] = alpha;
    ++fired;
  };
  walk<0, C, Ops>(act, S{}, 0, emit);
  if (fired == 0) return false;
  out.num_fired = fired;
  out.status = InferenceStatus::kOk;
  out.strength_sum = Ops::sum(sum_w);
  if (decoding_ == Decoding::kStrongestRule) {
    // The cell of every input's strongest set: min and product are monotone in each
    // membership, so no rule fires stronger than this one (min_i max_k mu_ik, or the
    // product of the maxima). Of an input's equal strongest sets the first wins.
    int strongest = 0;
#pragma GCC unroll 8
    for (size_t i = 0; i < static_cast<size_t>(N); ++i) {
      int best = 0;
      for (int j = 1; j < act.count[i]; ++j)
        if (act.mu[i][static_cast<size_t>(best)] < act.mu[i][static_cast<size_t>(j)]) best = j;
      strongest += act.offset[i][static_cast<size_t>(best)];
    }
    out.command = consequent_[static_cast<size_t>(strongest)];
    out.output = singleton_[static_cast<size_t>(out.command)];
  } else {
    out.output = Ops::ratio(sum_wc, sum_w);
    out.command = nearest_output(out.output);
  }
  return true;
}

template <class S, int N, int K>
void Flc<S, N, K>::infer(const Inputs& x, Result& out) const noexcept {
  const bool fired = conjunction_ == Conjunction::kMinimum
                         ? infer_impl<Conjunction::kMinimum>(x, out)
                         : infer_impl<Conjunction::kProduct>(x, out);
  if (fired) return;
  // A NaN input activates no set (every comparison with it is false, clamping keeps it NaN,
  // and a NaN membership is not > 0), so it always ends here: no rule fired. Only then is
  // it worth telling a fault from an honest "none".
  out.status = InferenceStatus::kNoRuleFired;
  for (const S& v : x)
    if (Ops::is_nan(v)) out.status = InferenceStatus::kFault;
  out.output = Ops::zero();
  out.command = -1;
  out.strength_sum = Ops::zero();
  out.num_fired = 0;
}

template <class S, int N, int K>
void Flc<S, N, K>::infer_double(const std::array<double, N>& x, Result& out) const noexcept {
  Inputs in;
  for (size_t i = 0; i < static_cast<size_t>(N); ++i) {
    if (std::isnan(x[i])) {
      out.status = InferenceStatus::kFault;
      out.output = Ops::zero();
      out.command = -1;
      out.strength_sum = Ops::zero();
      out.num_fired = 0;
      return;
    }
    in[i] = Ops::from_double(x[i]);
  }
  infer(in, out);
}

#define QF_INSTANTIATE_FLC(N, K)    \
  template class Flc<double, N, K>; \
  template class Flc<float, N, K>;  \
  template class Flc<Fixed, N, K>;
QF_FLC_SHAPES(QF_INSTANTIATE_FLC)
#undef QF_INSTANTIATE_FLC

}  // namespace quadfuzz::fuzzy
