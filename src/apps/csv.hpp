// Rows of numbers in CSV, as the programs read them (`quadfuzz flc eval` from stdin, the
// starts files of `quadfuzz eval`): one reader, so both accept the same numbers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quadfuzz::apps {

/// One number, surrounding blanks allowed; "nan", "inf" and "-inf" too (the caller decides
/// whether they are welcome). False if `s` is anything else.
bool parse_number(std::string_view s, double& out);

/// Every comma-separated field of `line` as a number; false if one is not a number.
bool parse_csv_row(const std::string& line, std::vector<double>& values);

}  // namespace quadfuzz::apps
