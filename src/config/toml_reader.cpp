#include "quadfuzz/config/toml_reader.hpp"
#include "quadfuzz/core/text_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadfuzz::config {

namespace {

bool bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

}  // namespace

std::string toml_text_problem(std::string_view text, const std::string& source) {
  enum class In { kCode, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral } in = In::kCode;
  int line = 1;
  bool line_start = true;  // only blanks so far on this line (outside strings)
  char buf[160];
  auto at = [&](const char* what, unsigned char c) {
    std::snprintf(buf, sizeof buf, ":%d: byte 0x%02X: %s", line, c, what);
    return source + buf;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;  // CRLF
    if (c == '\n') {
      if (in == In::kBasic || in == In::kLiteral)
        return source + ":" + std::to_string(line) + ": a single-line string is not closed";
      if (in == In::kComment) in = In::kCode;
      ++line;
      line_start = true;
      continue;
    }
    if ((c < 0x20 && c != '\t') || c == 0x7F)
      return at("a control character (TOML allows only tab, CR LF and LF)", c);
    switch (in) {
      case In::kCode:
        if (c >= 0x80)
          return at(
              "not ASCII outside a string or a comment (the keys and values of quadfuzz's "
              "TOML files are ASCII)",
              c);
        if (c == '#') {
          in = In::kComment;
        } else if (c == '"') {
          in = text.compare(i, 3, "\"\"\"") == 0 ? (i += 2, In::kMultiBasic) : In::kBasic;
        } else if (c == '\'') {
          in = text.compare(i, 3, "'''") == 0 ? (i += 2, In::kMultiLiteral) : In::kLiteral;
        } else if (c == '[' && line_start) {  // a table header: a key must follow
          size_t k = i + 1;
          if (k < text.size() && text[k] == '[') ++k;
          while (k < text.size() && (text[k] == ' ' || text[k] == '\t'))
            ++k;
          if (k >= text.size() || !(bare_key_char(text[k]) || text[k] == '"' || text[k] == '\''))
            return source + ":" + std::to_string(line) + ": a table header needs a key after '['";
        }
        if (c != ' ' && c != '\t') line_start = false;
        break;
      case In::kComment:
        break;
      case In::kBasic:
      case In::kMultiBasic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n' && text[i + 1] != '\r') {
          ++i;  // an escaped character (its validity is the parser's to judge)
        } else if (c == '"') {
          if (in == In::kBasic)
            in = In::kCode;
          else if (text.compare(i, 3, "\"\"\"") == 0)
            in = (i += 2, In::kCode);
        }
        break;
      case In::kLiteral:
      case In::kMultiLiteral:
        if (c == '\'') {
          if (in == In::kLiteral)
            in = In::kCode;
          else if (text.compare(i, 3, "'''") == 0)
            in = (i += 2, In::kCode);
        }
        break;
    }
  }
  return {};
}

std::optional<toml::table> parse_toml(const std::string& text, const std::string& source,
                                      std::vector<std::string>& errors) {
  // toml++ 3.3 (Debian 12) asserts, or reaches __builtin_unreachable (undefined behaviour
  // in a release build), on some malformed texts the fuzzer found (tests/fuzz/corpus):
  // those are refused here first.
  if (std::string p = toml_text_problem(core::without_bom(text), source); !p.empty()) {
    errors.push_back(std::move(p));
    return std::nullopt;
  }
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    errors.push_back(source + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
    return std::nullopt;
  }
}

std::string toml_where(const std::string& source, const toml::node& n) {
  return source + ":" + std::to_string(n.source().begin.line);
}

std::optional<std::string> read_text_file(const std::string& path,
                                          std::vector<std::string>& errors) {
  std::string text;
  if (std::string e = core::read_text_file(path, core::kMaxConfigBytes, text); !e.empty()) {
    errors.push_back(std::move(e));
    return std::nullopt;
  }
  return text;
}

void ReadContext::error(const toml::node& n, const std::string& name, const std::string& what) {
  errors.push_back(toml_where(source, n) + ": " + name + ": " + what);
}

namespace {

template <class T>
Schema::Reader number_reader(T& out, double lo, double hi, const char* unit, double to_code) {
  return
      [&out, lo, hi, unit, to_code](const toml::node& n, const std::string& name, ReadContext& c) {
        const std::optional<double> v = n.value<double>();
        if (!v || !std::isfinite(*v) || *v < lo || *v > hi) {
          std::ostringstream os;
          os << "expected a number in [" << lo << ", " << hi << "]" << (unit[0] ? " " : "") << unit;
          c.error(n, name, os.str());
          return;
        }
        out = *v * to_code;
      };
}

}  // namespace

Schema& Schema::number(const char* key, double& out, double lo, double hi, const char* unit,
                       double to_code) {
  return custom(key, number_reader(out, lo, hi, unit, to_code));
}

Schema& Schema::number(const char* key, std::optional<double>& out, double lo, double hi,
                       const char* unit, double to_code) {
  return custom(key, number_reader(out, lo, hi, unit, to_code));
}

Schema& Schema::degrees(const char* key, double& out_rad, double lo, double hi) {
  return number(key, out_rad, lo, hi, "deg", M_PI / 180);
}

Schema& Schema::degrees(const char* key, std::optional<double>& out_rad, double lo, double hi) {
  return number(key, out_rad, lo, hi, "deg", M_PI / 180);
}

namespace {

template <class T>
Schema::Reader integer_reader(T& out, int64_t lo, int64_t hi) {
  return [&out, lo, hi](const toml::node& n, const std::string& name, ReadContext& c) {
    const std::optional<int64_t> v = n.value_exact<int64_t>();
    if (!v || *v < lo || *v > hi) {
      c.error(n, name,
              "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return;
    }
    out = static_cast<T>(*v);
  };
}

}  // namespace

Schema& Schema::integer(const char* key, int& out, int64_t lo, int64_t hi) {
  return custom(key, integer_reader(out, lo, hi));
}

Schema& Schema::integer(const char* key, uint64_t& out, int64_t lo, int64_t hi) {
  return custom(key, integer_reader(out, lo, hi));
}

Schema& Schema::path(const char* key, std::string& out, const std::string& base_dir) {
  return custom(key,
                [&out, base_dir](const toml::node& n, const std::string& name, ReadContext& c) {
                  if (const auto v = n.value<std::string>())
                    out = (std::filesystem::path(base_dir) / *v).lexically_normal().string();
                  else
                    c.error(n, name, "expected a path (string)");
                });
}

Schema& Schema::boolean(const char* key, bool& out) {
  return custom(key, [&out](const toml::node& n, const std::string& name, ReadContext& c) {
    if (const toml::value<bool>* v = n.as_boolean())
      out = v->get();
    else
      c.error(n, name, "expected true or false");
  });
}

Schema& Schema::table(const char* key, Schema sub) {
  std::vector<std::string> sub_keys = sub.keys();
  custom(key, [sub = std::move(sub)](const toml::node& n, const std::string& name, ReadContext& c) {
    if (const toml::table* t = n.as_table())
      sub.read(*t, name, c);
    else
      c.error(n, name, "expected a table ([" + name + "])");
  });
  entries_.back().sub_keys = std::move(sub_keys);
  return *this;
}

std::vector<std::string> Schema::keys(const std::string& prefix) const {
  const std::string dotted = prefix.empty() ? "" : prefix + ".";
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    out.push_back(dotted + e.key);
    for (const std::string& k : e.sub_keys)
      out.push_back(dotted + e.key + "." + k);
  }
  return out;
}

Schema& Schema::custom(const char* key, Reader read) {
  entries_.push_back({key, std::move(read), {}});
  return *this;
}

void Schema::read(const toml::table& t, const std::string& prefix, ReadContext& c) const {
  const std::string dotted = prefix.empty() ? "" : prefix + ".";
  for (const auto& [key, node] : t) {
    bool known = false;
    for (const Entry& e : entries_)
      known = known || e.key == key.str();
    if (known) continue;
    std::string list;
    for (const Entry& e : entries_)
      list += (list.empty() ? "" : ", ") + e.key;
    c.error(node, dotted + std::string(key.str()), "unknown key (expected one of " + list + ")");
  }
  for (const Entry& e : entries_)
    if (const toml::node* n = t.get(e.key)) e.read(*n, dotted + e.key, c);
}

std::vector<std::string> read_toml(const std::string& text, const std::string& source,
                                   const Schema& schema) {
  ReadContext c;
  c.source = source;
  if (const std::optional<toml::table> root = parse_toml(text, source, c.errors))
    schema.read(*root, "", c);
  return std::move(c.errors);
}

}  // namespace quadfuzz::config
