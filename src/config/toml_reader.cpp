#include "quadfuzz/config/toml_reader.hpp"
#include "quadfuzz/core/text_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace quadfuzz::config {

std::optional<toml::table> parse_toml(const std::string& text, const std::string& source,
                                      std::vector<std::string>& errors) {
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
