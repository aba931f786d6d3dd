#pragma once
// The one reader of micro3d's CSV tables (population/gen-NNN.csv, front.csv,
// the co-evolution measures, robustness.csv). They are written by micro3d:
// no quoting, since no field holds a comma (numbers, 0/1 strings, names).
// Errors are InputError naming the file, and the line for a bad row.
#include <functional>
#include <string>
#include <vector>

namespace micro3d {

// "a,b,c": the fields between commas ("a,,b" has an empty middle one).
std::vector<std::string> split_csv_line(const std::string& line);

// "id,rank,...": the header line of `columns`.
std::string csv_header(const std::vector<std::string>& columns);

// Called for each data line with its cells (as many as the header's) and
// "FILE:LINE: ", the prefix of the messages the callback throws.
using CsvRowReader =
    std::function<void(const std::vector<std::string>& cells, const std::string& where)>;

// Reads `path`, whose first line must be exactly `columns` (a missing
// column is named), calling `row` for every non-empty line after it. CRLF
// line ends are accepted.
void read_csv_rows(const std::string& path, const std::vector<std::string>& columns,
                   const CsvRowReader& row);

}  // namespace micro3d
