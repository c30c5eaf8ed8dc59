// TOML text for the host's configuration files (scenarios, the step model), read with toml++:
// a syntax error becomes "SOURCE:LINE: description", a node's place "SOURCE:LINE".
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <vector>

namespace quadfuzz::sim {

/// The parsed table; nullopt, with the syntax error appended to `errors`, if the text is not
/// TOML.
std::optional<toml::table> parse_toml(const std::string& text, const std::string& source,
                                      std::vector<std::string>& errors);

/// "SOURCE:LINE" of a node.
std::string toml_where(const std::string& source, const toml::node& n);

}  // namespace quadfuzz::sim
