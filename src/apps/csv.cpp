#include "csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <utility>

namespace quadfuzz::apps {
namespace {

// A field without its surrounding blanks (and a CR left by a CRLF line end).
std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

bool parse_number(std::string_view s, double& out) {
  s = trimmed(s);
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
    const std::string_view f = trimmed(std::string_view(line).substr(start, comma - start));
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

StartsLoad parse_starts(const std::string& text, const std::string& source,
                        const sim::WorldSpec& world) {
  StartsLoad out;
  std::istringstream f(text);
  std::string line;
  std::vector<double> v;
  bool first_row = true;
  for (int n = 1; std::getline(f, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (std::exchange(first_row, false) && is_header_row(line)) continue;
    const std::string where = source + ":" + std::to_string(n) + ": ";
    const bool ok = parse_csv_row(line, v) && (v.size() == 5 || v.size() == 7) &&
                    std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
    if (!ok) {
      out.errors.push_back(where +
                           "expected 5 numbers x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm (or 7: "
                           "then ball_vx_mm_s,ball_vy_mm_s)");
      continue;
    }
    Start s{v[0], v[1], v[2], v[3], v[4]};
    if (v.size() == 7) {
      s.ball_vx_mm_s = v[5];
      s.ball_vy_mm_s = v[6];
    }
    const std::vector<std::string> problems =
        sim::start_problems(world, {s.x_mm / 1e3, s.y_mm / 1e3, s.heading_deg * M_PI / 180},
                            sim::Vec3(s.ball_x_mm / 1e3, s.ball_y_mm / 1e3, 0));
    for (const std::string& e : problems)
      out.errors.push_back(where + e);
    if (problems.empty()) out.starts.push_back(s);
  }
  if (out.starts.empty() && out.errors.empty()) out.errors.push_back(source + ": no starts");
  return out;
}

}  // namespace quadfuzz::apps
