// The host's configuration files (scenarios, the step model, the robot's parameters) are
// TOML, read with toml++. This is the one reader they share: a Schema binds each key of a
// table to the field it fills, with its range and unit, written once; reading it checks
// every key, converts the file's units to the code's, and reports every problem as
// "FILE:LINE: section.key: expected ..." -- unknown keys included (a typo must not fall
// back to a default in silence). Fields the file does not name keep their values, so a
// schema is bound to a struct holding the defaults. Host side (heap, exceptions inside
// toml++).
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace quadfuzz::config {

/// The parsed table; nullopt, with the syntax error appended to `errors` as
/// "SOURCE:LINE: description", if the text is not TOML.
std::optional<toml::table> parse_toml(const std::string& text, const std::string& source,
                                      std::vector<std::string>& errors);

/// Why `text` is refused before toml++ sees it ("SOURCE:LINE: ..."; empty: it is not): a
/// control character other than tab and line ends, a non-ASCII byte outside a string or a
/// comment, a table header without a key, a single-line string left open. toml++ 3.3
/// mis-handles these (an assertion, or undefined behaviour in a release build).
std::string toml_text_problem(std::string_view text, const std::string& source);

/// "SOURCE:LINE" of a node.
std::string toml_where(const std::string& source, const toml::node& n);

/// The file's text; nullopt, with "PATH: cannot open for reading" appended, if it cannot be
/// read.
std::optional<std::string> read_text_file(const std::string& path,
                                          std::vector<std::string>& errors);

/// Where errors go while a file is read.
struct ReadContext {
  std::string source;  // the file's name, as errors print it
  std::vector<std::string> errors;
  void error(const toml::node& n, const std::string& name, const std::string& what);
};

class Schema {
 public:
  /// Reads one key's node; `name` is its dotted name for errors ("camera.ball_dropout").
  using Reader = std::function<void(const toml::node&, const std::string& name, ReadContext&)>;

  /// A number (integer or float) in [lo, hi] in the file's unit, stored as value * to_code
  /// (e.g. a file in mm, a field in m: 1e-3).
  Schema& number(const char* key, double& out, double lo, double hi, const char* unit = "",
                 double to_code = 1);
  /// The same into an optional: set only when the file names the key.
  Schema& number(const char* key, std::optional<double>& out, double lo, double hi,
                 const char* unit = "", double to_code = 1);
  /// A number in degrees in [lo, hi], stored in radians.
  Schema& degrees(const char* key, double& out_rad, double lo, double hi);
  Schema& degrees(const char* key, std::optional<double>& out_rad, double lo, double hi);
  /// An integer in [lo, hi].
  Schema& integer(const char* key, int& out, int64_t lo, int64_t hi);
  Schema& integer(const char* key, uint64_t& out, int64_t lo, int64_t hi);
  /// A string path relative to `base_dir`, stored resolved.
  Schema& path(const char* key, std::string& out, const std::string& base_dir);
  /// true or false (TOML booleans only: 0 and 1 are refused).
  Schema& boolean(const char* key, bool& out);
  /// One of the named values.
  template <class E>
  Schema& choice(const char* key, E& out, std::vector<std::pair<std::string, E>> names) {
    std::string expected;
    for (size_t i = 0; i < names.size(); ++i)
      expected += (i == 0                  ? ""
                   : i + 1 == names.size() ? " or "
                                           : ", ") +
                  ("\"" + names[i].first + "\"");
    return custom(
        key, [&out, names, expected](const toml::node& n, const std::string& name, ReadContext& c) {
          if (const auto v = n.value<std::string>())
            for (const auto& [text, value] : names)
              if (*v == text) {
                out = value;
                return;
              }
          c.error(n, name, "expected " + expected);
        });
  }
  /// A table of its own ([key]), read with `sub`.
  Schema& table(const char* key, Schema sub);
  /// Any other kind of value.
  Schema& custom(const char* key, Reader read);

  /// Reads `t` (its dotted name `prefix`, empty at the root) into the bound fields.
  void read(const toml::table& t, const std::string& prefix, ReadContext& c) const;
  /// Every key's dotted name, the tables' own keys included ("camera.focal_px").
  std::vector<std::string> keys(const std::string& prefix = "") const;

 private:
  struct Entry {
    std::string key;
    Reader read;
    std::vector<std::string> sub_keys;  // a table's: its keys, dotted from the table
  };
  std::vector<Entry> entries_;
};

/// Parses `text` and reads its root table with `schema`; the errors (none: every bound field
/// now holds the file's value or kept its own).
std::vector<std::string> read_toml(const std::string& text, const std::string& source,
                                   const Schema& schema);

}  // namespace quadfuzz::config
