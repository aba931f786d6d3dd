#include "rundir/run_directory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"

namespace micro3d {

std::string genome_to_bits(const Genome& g) {
  std::string s(g.size(), '0');
  for (std::size_t i = 0; i < g.size(); ++i) s[i] = g[i] ? '1' : '0';
  return s;
}

bool bits_to_genome(const std::string& s, Genome& g) {
  g.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '0' && s[i] != '1') return false;
    g[i] = static_cast<std::uint8_t>(s[i] - '0');
  }
  return true;
}

namespace {

namespace fs = std::filesystem;

template <typename T>
bool parse_number(const std::string& s, T& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::vector<std::string> columns_of(const std::vector<std::string>& objective_names) {
  std::vector<std::string> columns{"id", "rank", "crowding"};
  columns.insert(columns.end(), objective_names.begin(), objective_names.end());
  columns.push_back("chromosome");
  return columns;
}

// One row of a population CSV; `where` is "FILE:LINE: ".
Individual parse_row(const std::vector<std::string>& cells, const std::vector<std::string>& names,
                     const std::string& where) {
  auto fail = [&](const std::string& what) { throw InputError(where + what); };
  Individual ind;
  if (!parse_number(cells[0], ind.id)) fail("id '" + cells[0] + "' is not a whole number");
  if (!parse_number(cells[1], ind.rank) || ind.rank < 0)
    fail("rank '" + cells[1] + "' is not a whole number >= 0");
  // Boundary members of a front have an infinite crowding distance.
  if (!parse_number(cells[2], ind.crowding) || std::isnan(ind.crowding) || ind.crowding < 0)
    fail("crowding '" + cells[2] + "' is not a number >= 0 (or inf)");
  for (std::size_t k = 0; k < names.size(); ++k) {
    double v = 0;
    if (!parse_number(cells[3 + k], v) || !std::isfinite(v))
      fail(names[k] + " '" + cells[3 + k] + "' is not a finite number");
    ind.objectives.push_back(v);
  }
  if (!bits_to_genome(cells.back(), ind.genome)) fail("chromosome: not a 0/1 string");
  return ind;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] < b[k]) return false;
    better |= a[k] > b[k];
  }
  return better;
}

}  // namespace

std::string generation_file_name(int generation) {
  char name[32];
  std::snprintf(name, sizeof name, "population/gen-%03d.csv", generation);
  return name;
}

bool generation_of_file_name(const std::string& name, int& generation) {
  constexpr std::string_view kPrefix = "gen-", kSuffix = ".csv";
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.rfind(kPrefix, 0) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
    return false;
  const std::string digits =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  generation = std::stoi(digits);
  return true;
}

std::map<int, std::string> generation_files(const std::string& run_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) throw InputError(run_dir + ": no such run directory");
  const fs::path population = fs::path(run_dir) / "population";
  if (!fs::is_directory(population, ec))
    throw InputError(population.string() + ": no such directory (is " + run_dir +
                     " a run directory of micro3d evolve?)");
  std::map<int, std::string> files;
  fs::directory_iterator it(population, ec), end;
  if (ec) throw InputError(population.string() + ": cannot list: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(population.string() + ": cannot list: " + ec.message());
    int g = 0;
    if (it->is_regular_file(ec) && generation_of_file_name(it->path().filename().string(), g))
      files.emplace(g, it->path().string());
  }
  if (files.empty()) throw InputError(population.string() + ": no gen-NNN.csv files");
  return files;
}

std::string population_csv(const std::vector<Individual>& individuals,
                           const std::vector<std::string>& names) {
  // Appends piece by piece (GCC 12 warns falsely on "," + string).
  std::string out = csv_header(columns_of(names));
  out.append("\n");
  for (const auto& ind : individuals) {
    out.append(std::to_string(ind.id)).append(",").append(std::to_string(ind.rank));
    out.append(",").append(exact_decimal(ind.crowding));
    for (double v : ind.objectives) out.append(",").append(exact_decimal(v));
    out.append(",").append(genome_to_bits(ind.genome)).append("\n");
  }
  return out;
}

std::vector<Individual> read_population_csv(const std::string& path,
                                            const std::vector<std::string>& names) {
  std::vector<Individual> out;
  read_csv_rows(path, columns_of(names),
                [&](const std::vector<std::string>& cells, const std::string& where) {
                  out.push_back(parse_row(cells, names, where));
                });
  return out;
}

std::vector<Individual> nondominated_set(const std::vector<Individual>& all) {
  // A NaN compares with nothing: it neither dominates nor is dominated.
  std::vector<const Individual*> comparable;
  for (const auto& a : all)
    if (std::none_of(a.objectives.begin(), a.objectives.end(),
                     [](double v) { return std::isnan(v); }))
      comparable.push_back(&a);
  std::vector<Individual> out;
  for (const Individual* a : comparable) {
    bool dominated = false, duplicate = false;
    for (const Individual* b : comparable)
      dominated |=
          b->objectives.size() == a->objectives.size() && dominates(b->objectives, a->objectives);
    for (const auto& o : out) duplicate |= o.objectives == a->objectives;
    if (!dominated && !duplicate) out.push_back(*a);
  }
  std::stable_sort(out.begin(), out.end(), [](const Individual& x, const Individual& y) {
    for (std::size_t k = 0; k < x.objectives.size() && k < y.objectives.size(); ++k)
      if (x.objectives[k] != y.objectives[k])
        return k == 0 ? x.objectives[k] < y.objectives[k] : x.objectives[k] > y.objectives[k];
    return false;
  });
  return out;
}

}  // namespace micro3d
