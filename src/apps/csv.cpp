#include "csv.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace quadfuzz::apps {

bool parse_number(std::string_view s, double& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  if (s == "nan" || s == "NaN" || s == "-nan") return out = std::nan(""), true;
  if (s == "inf" || s == "+inf" || s == "Inf") return out = HUGE_VAL, true;
  if (s == "-inf" || s == "-Inf") return out = -HUGE_VAL, true;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

bool parse_csv_row(const std::string& line, std::vector<double>& values) {
  values.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    double v = 0;
    if (!parse_number(std::string_view(line).substr(start, comma - start), v)) return false;
    values.push_back(v);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

bool is_header_row(const std::string& line) {
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    std::string_view f = std::string_view(line).substr(start, comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t'))
      f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r'))
      f.remove_suffix(1);
    double unused = 0;
    if (f.empty() || parse_number(f, unused)) return false;
    if (!(std::isalpha(static_cast<unsigned char>(f.front())) || f.front() == '_')) return false;
    for (const char c : f)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
            c == ' '))
        return false;
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

}  // namespace quadfuzz::apps
