// The cross-target golden tables of the shipped approach FLCs (config/approach_ball.fll, the
// paper's form; config/approach_strongest_learned.fll, the strongest-rule form): one line per
// input triple with the Q16.16 engine's raw results and the double engine's result bits, for
// Mamdani min and for the product conjunction. make_fuzzy_golden writes a table on the host
// (tests/fuzzy/data/approach_golden.csv, approach_strongest_golden.csv); test_fuzzy_golden
// recomputes every line on each target and expects the same text, so any difference in a bit
// shows.
#pragma once

#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::fuzzy::golden {

using Raw3 = std::array<int32_t, 3>;

struct Engines {
  ApproachFlc<Fixed> fixed_min, fixed_product;
  ApproachFlc<double> double_min, double_product;
};

inline std::optional<Engines> engines(const std::string& fll_path, std::string* error) {
  const FllResult r = read_fll_file(fll_path);
  if (!r.spec) {
    *error = r.errors.empty() ? fll_path + ": unreadable" : r.errors[0];
    return std::nullopt;
  }
  FlcSpec product = *r.spec;
  product.conjunction = Conjunction::kProduct;
  std::vector<std::string> errors;
  auto fm = ApproachFlc<Fixed>::build(*r.spec, &errors);
  auto fp = ApproachFlc<Fixed>::build(product, &errors);
  auto dm = ApproachFlc<double>::build(*r.spec, &errors);
  auto dp = ApproachFlc<double>::build(product, &errors);
  if (!fm || !fp || !dm || !dp) {
    *error = errors.empty() ? fll_path + ": does not fit ApproachFlc" : errors[0];
    return std::nullopt;
  }
  return Engines{*fm, *fp, *dm, *dp};
}

inline uint64_t bits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

/// One line: theta, size, alpha as raw Q16.16; then, Q16.16 with min: status, raw output,
/// command, raw strength sum, rules fired; Q16.16 with product: status, raw output, command;
/// double with min and with product: output bits (hex), command.
inline std::string line(const Engines& e, const Raw3& in) {
  const ApproachFlc<Fixed>::Inputs xf = {Fixed::from_raw(in[0]), Fixed::from_raw(in[1]),
                                         Fixed::from_raw(in[2])};
  const ApproachFlc<double>::Inputs xd = {xf[0].to_double(), xf[1].to_double(), xf[2].to_double()};
  const auto fm = e.fixed_min.infer(xf);
  const auto fp = e.fixed_product.infer(xf);
  const auto dm = e.double_min.infer(xd);
  const auto dp = e.double_product.infer(xd);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%" PRId32 ",%" PRId32 ",%" PRId32 ",%d,%" PRId32 ",%d,%" PRId32 ",%d,%d,%" PRId32
                ",%d,%016" PRIx64 ",%d,%016" PRIx64 ",%d",
                in[0], in[1], in[2], static_cast<int>(fm.status), fm.output.raw(), fm.command,
                fm.strength_sum.raw(), fm.num_fired, static_cast<int>(fp.status), fp.output.raw(),
                fp.command, bits(dm.output), dm.command, bits(dp.output), dp.command);
  return buf;
}

}  // namespace quadfuzz::fuzzy::golden
