#include "quadfuzz/sim/toml_text.hpp"

namespace quadfuzz::sim {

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

}  // namespace quadfuzz::sim
