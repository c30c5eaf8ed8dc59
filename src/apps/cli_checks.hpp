// The command line's number checks: what the same key in a file gets. CLI11's own Range,
// PositiveNumber and NonNegativeNumber let NaN through (every comparison with it is false)
// and its unsigned options take "-1" as 2^64 - 1; these do not. Header-only: the host CLI
// and quadfuzz-robot (also built for the targets) share it.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace quadfuzz::apps {

/// A finite number in [lo, hi].
inline CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v))
          return "expected a finite number, got '" + text + "'";
        if (v < lo || v > hi)
          return "expected a number in [" + CLI::detail::to_string(lo) + ", " +
                 CLI::detail::to_string(hi) + "], got " + text;
        return {};
      },
      "NUMBER in [" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]");
}

/// A finite number > 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v > 0))
          return "expected a finite number > 0, got '" + text + "'";
        return {};
      },
      "POSITIVE");
}

/// A finite number >= 0.
inline CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v >= 0))
          return "expected a finite number >= 0, got '" + text + "'";
        return {};
      },
      "NONNEGATIVE");
}

/// A seed: a whole number in [0, 2^63 - 1], digits only (the scenario files' range).
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string bad =
            "expected a whole number in [0, 9223372036854775807], got '" + text + "'";
        if (text.empty() || text.size() > 19) return bad;
        for (const char c : text)
          if (c < '0' || c > '9') return bad;
        if (text.size() == 19 && text > "9223372036854775807") return bad;
        return {};
      },
      "SEED");
}

/// With `anchor` (say --resume) given, every other option of `cmd` given but those in
/// `allowed` is refused by name: a resumed run keeps the settings its checkpoint holds, and
/// an option that would be ignored must not be taken in silence. Throws
/// CLI::ValidationError naming them.
inline void refuse_beside(const CLI::App& cmd, const std::string& anchor,
                          const std::vector<std::string>& allowed) {
  const CLI::Option* a = cmd.get_option_no_throw(anchor);
  if (a == nullptr || a->count() == 0) return;
  std::string refused;
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt == a || opt->count() == 0 || name == "--help") continue;
    bool ok = false;
    for (const std::string& n : allowed)
      ok = ok || n == name;
    if (!ok) refused += (refused.empty() ? "" : ", ") + name;
  }
  if (refused.empty()) return;
  std::string keep;
  for (const std::string& n : allowed)
    keep += (keep.empty() ? "" : ", ") + n;
  throw CLI::ValidationError(refused, "not with " + anchor +
                                          ": the run keeps the settings it started with (its "
                                          "checkpoint and command.json); only " +
                                          keep + " may be given beside " + anchor);
}

/// The exit status for a CLI11 error: the project's own (CLI::RuntimeError(2): bad input,
/// 3: a failure while running) as it is; any other refused command line -- a number out of
/// range, an unknown option -- is bad input too: 2 (CLI11 would say 105, 109, ...). Help
/// and version: 0. CLI11 prints the message.
inline int exit_status(const CLI::App& app, const CLI::ParseError& e) {
  const int rc = app.exit(e);
  if (rc == 0 || dynamic_cast<const CLI::RuntimeError*>(&e) != nullptr) return rc;
  return 2;
}

}  // namespace quadfuzz::apps
