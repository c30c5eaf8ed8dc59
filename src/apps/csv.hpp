// Rows of numbers in CSV, as the programs read them (`quadfuzz flc eval` from stdin, the
// starts files of `quadfuzz eval`): one reader, so both accept the same numbers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quadfuzz/sim/world.hpp"

namespace quadfuzz::apps {

/// One number, surrounding blanks allowed; "nan", "inf" and "-inf" too (the caller decides
/// whether they are welcome). False if `s` is anything else.
bool parse_number(std::string_view s, double& out);

/// Every comma-separated field of `line` as a number; false if one is not a number.
bool parse_csv_row(const std::string& line, std::vector<double>& values);

/// A header row: every field a name (a letter or '_' first, then letters, digits, '_', '.',
/// '-' or blanks) and none a number. A row that is neither numbers nor names ("1e400,16,20",
/// "0,,0") is an error for the caller to report, never a header to skip.
bool is_header_row(const std::string& line);

/// One row of a starts file (`quadfuzz eval --starts`), in the file's units; the ball's
/// velocity (a shot rolling at the start) 0 unless the row gives it.
struct Start {
  double x_mm, y_mm, heading_deg, ball_x_mm, ball_y_mm;
  double ball_vx_mm_s = 0, ball_vy_mm_s = 0;
};

struct StartsLoad {
  std::vector<Start> starts;
  std::vector<std::string> errors;  // "SOURCE:LINE: ..."; none: every row is a start
};

/// A starts file's text: x_mm,y_mm,heading_deg,ball_x_mm,ball_y_mm per row, optionally then
/// ball_vx_mm_s,ball_vy_mm_s (the ball rolling at the start: the block task's shots); '#'
/// comments, blank lines and a header row allowed, CRLF too. Every row must be 5 or 7 finite
/// numbers and a start `world` can take (sim::start_problems); a file without a row is an
/// error.
StartsLoad parse_starts(const std::string& text, const std::string& source,
                        const sim::WorldSpec& world);

}  // namespace quadfuzz::apps
