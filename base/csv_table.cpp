#include "base/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "base/input_error.hpp"

namespace micro3d {
namespace {

void check_header(const std::string& path, const std::string& line,
                  const std::vector<std::string>& columns) {
  const std::string expected = csv_header(columns);
  if (line == expected) return;
  const std::vector<std::string> header = split_csv_line(line);
  for (const auto& c : columns)
    if (std::find(header.begin(), header.end(), c) == header.end())
      throw InputError(path + ":1: no column '" + c + "' in the header (expected '" + expected +
                       "')");
  throw InputError(path + ":1: expected the header '" + expected + "'");
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::string csv_header(const std::vector<std::string>& columns) {
  std::string s;
  for (const auto& c : columns) s.append(s.empty() ? "" : ",").append(c);
  return s;
}

void read_csv_rows(const std::string& path, const std::vector<std::string>& columns,
                   const CsvRowReader& row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path + ":1: empty file (expected the header '" + csv_header(columns) + "')");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  check_header(path, line, columns);
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (cells.size() != columns.size())
      throw InputError(where + std::to_string(cells.size()) + " fields, the header has " +
                       std::to_string(columns.size()));
    row(cells, where);
  }
  if (in.bad()) throw InputError(path + ": cannot read: " + std::strerror(errno));
}

}  // namespace micro3d
