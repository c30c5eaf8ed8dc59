#include "flc_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <variant>

#include "csv.hpp"
#include "quadfuzz/core/text_file.hpp"
#include "quadfuzz/fuzzy/flc.hpp"
#include "quadfuzz/fuzzy/fll.hpp"

namespace quadfuzz::apps {
namespace {

using fuzzy::Fixed;
using fuzzy::FlcSpec;

// One FLC of whatever shape the file has: the first instantiated shape that fits.
template <class S, int N, int K>
bool try_shape(const FlcSpec& spec, auto& run) {
  using Engine = fuzzy::Flc<S, N, K>;
  if (!Engine::fits(spec)) return false;
  std::vector<std::string> errors;
  auto engine = Engine::build(spec, &errors);
  if (!engine) {
    for (const auto& e : errors)
      std::cerr << "quadfuzz flc: " << e << "\n";
    run.failed = true;
    return true;
  }
  run(*engine);
  return true;
}

template <class S, class Run>
bool dispatch(const FlcSpec& spec, Run& run) {
#define QF_TRY(N, K) \
  if (try_shape<S, N, K>(spec, run)) return true;
  QF_FLC_SHAPES(QF_TRY)
#undef QF_TRY
  return false;
}

struct EvalRun {
  bool failed = false;
  int exit_code = 0;
  template <class Engine>
  void operator()(const Engine& engine) {
    using S = typename Engine::Scalar;
    constexpr int N = Engine::kInputs;
    typename Engine::Result result;
    std::string line;
    std::vector<double> values;
    int line_no = 0;
    bool first_data_line = true;
    while (std::getline(std::cin, line)) {
      ++line_no;
      if (line_no == 1) line.erase(0, line.size() - core::without_bom(line).size());
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      if (!parse_csv_row(line, values)) {
        if (first_data_line && is_header_row(line)) {  // names, not numbers
          first_data_line = false;
          continue;
        }
        std::cerr << "quadfuzz flc eval: stdin:" << line_no << ": expected " << N
                  << " comma-separated numbers, got '" << line << "'\n";
        exit_code = 2;
        return;
      }
      first_data_line = false;
      if (static_cast<int>(values.size()) != N) {
        std::cerr << "quadfuzz flc eval: stdin:" << line_no << ": expected " << N
                  << " columns (one per input), got " << values.size() << "\n";
        exit_code = 2;
        return;
      }
      std::array<double, N> x{};
      for (int i = 0; i < N; ++i)
        x[static_cast<size_t>(i)] = values[static_cast<size_t>(i)];
      engine.infer_double(x, result);
      switch (result.status) {
        case fuzzy::InferenceStatus::kOk:
          std::printf("%.17g\n", fuzzy::ScalarOps<S>::to_double(result.output));
          break;
        case fuzzy::InferenceStatus::kNoRuleFired:
          std::puts("none");
          break;
        case fuzzy::InferenceStatus::kFault:
          std::puts("fault");
          break;
      }
    }
  }
};

struct CheckRun {
  bool failed = false;
  template <class Engine>
  void operator()(const Engine&) {}
};

// Output commands whose singletons differ in the FLL but are one value in scalar type S
// (Q16.16's step is 1/65536): the engine could not tell them apart. Each as "A = x and
// B = y are both z in <name>".
template <class S>
std::vector<std::string> merged_singletons(const FlcSpec& spec, const char* name) {
  std::vector<std::string> out;
  using Ops = fuzzy::ScalarOps<S>;
  for (size_t i = 0; i < spec.outputs.size(); ++i)
    for (size_t j = i + 1; j < spec.outputs.size(); ++j) {
      const auto& a = spec.outputs[i];
      const auto& b = spec.outputs[j];
      const double va = Ops::to_double(Ops::from_double(a.value));
      if (a.value != b.value && va == Ops::to_double(Ops::from_double(b.value))) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s = %.17g and %s = %.17g are both %.17g in %s",
                      a.name.c_str(), a.value, b.name.c_str(), b.value, va, name);
        out.push_back(buf);
      }
    }
  return out;
}

std::optional<FlcSpec> load(const std::string& path) {
  auto r = fuzzy::read_fll_file(path);
  for (const auto& e : r.errors)
    std::cerr << e << "\n";
  return r.spec;
}

}  // namespace

void add_flc_command(CLI::App& app) {
  auto* flc = app.add_subcommand("flc", "The fuzzy logic controller engine");
  flc->require_subcommand(1);

  struct EvalOptions {
    std::string fll, scalar = "double";
    bool clamp = false;
  };
  auto opts = std::make_shared<EvalOptions>();
  auto* eval = flc->add_subcommand(
      "eval",
      "Read CSV rows of input values on stdin (one column per input, in the FLL's order; '#' "
      "lines and a header skipped); write one line per row: the crisp output (%.17g), 'none' "
      "when no rule fired, 'fault' for a NaN input");
  eval->add_option("--fll", opts->fll, "FLL file")->required()->check(CLI::ExistingFile);
  eval->add_option("--scalar", opts->scalar, "number type of the engine")
      ->check(CLI::IsMember({"double", "float", "fixed"}));
  eval->add_flag("--clamp", opts->clamp, "clamp inputs to their variables' ranges");
  eval->callback([opts] {
    auto spec = load(opts->fll);
    if (!spec) throw CLI::RuntimeError(2);
    if (opts->clamp) spec->clamp_inputs = true;
    EvalRun run;
    bool shaped = opts->scalar == "double"  ? dispatch<double>(*spec, run)
                  : opts->scalar == "float" ? dispatch<float>(*spec, run)
                                            : dispatch<Fixed>(*spec, run);
    if (!shaped) {
      std::cerr << opts->fll << ": no engine shape for " << spec->inputs.size()
                << " inputs of these set counts\n";
      throw CLI::RuntimeError(2);
    }
    if (run.failed) throw CLI::RuntimeError(2);
    if (run.exit_code) throw CLI::RuntimeError(run.exit_code);
  });

  auto check_fll = std::make_shared<std::string>();
  auto* check = flc->add_subcommand("check", "Validate an FLL file and print a summary");
  check->add_option("--fll", *check_fll, "FLL file")->required()->check(CLI::ExistingFile);
  check->callback([check_fll] {
    auto spec = load(*check_fll);
    if (!spec) throw CLI::RuntimeError(2);
    // Every scalar type must accept it (the fixed-point range is the narrowest).
    for (const char* scalar : {"double", "float", "fixed"}) {
      CheckRun run;
      const std::string s = scalar;
      const bool shaped = s == "double"  ? dispatch<double>(*spec, run)
                          : s == "float" ? dispatch<float>(*spec, run)
                                         : dispatch<Fixed>(*spec, run);
      if (!shaped || run.failed) {
        std::cerr << *check_fll << ": not representable by the " << scalar << " engine\n";
        throw CLI::RuntimeError(2);
      }
    }
    std::vector<std::string> merged = merged_singletons<float>(*spec, "float");
    for (std::string& m : merged_singletons<Fixed>(*spec, "Q16.16"))
      merged.push_back(std::move(m));
    for (const std::string& m : merged)
      std::cerr << *check_fll << ": output " << spec->output_name << ": " << m
                << ": distinct commands must stay distinct in every scalar type\n";
    if (!merged.empty()) throw CLI::RuntimeError(2);
    std::printf("%s: ok: engine '%s', %zu inputs, %d rules, %zu singletons, %s, %s inputs\n",
                check_fll->c_str(), spec->name.c_str(), spec->inputs.size(), spec->rule_count(),
                spec->outputs.size(),
                spec->conjunction == fuzzy::Conjunction::kMinimum ? "minimum" : "product",
                spec->clamp_inputs ? "clamped" : "unclamped");
    for (const auto& in : spec->inputs) {
      std::printf("  input %s [%g, %g]:", in.name.c_str(), in.min, in.max);
      for (const auto& set : in.sets)
        std::printf(" %s(%g %g %g %g)", set.name.c_str(), set.shape.a, set.shape.b, set.shape.c,
                    set.shape.d);
      std::printf("\n");
    }
    std::printf("  output %s:", spec->output_name.c_str());
    for (const auto& o : spec->outputs)
      std::printf(" %s=%g", o.name.c_str(), o.value);
    std::printf("\n");
  });
}

}  // namespace quadfuzz::apps
