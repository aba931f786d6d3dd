#include "experiment/sweep_design.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

// At most this many cells: a sweep is a set of whole experiments.
constexpr std::size_t kMaxCells = 4096;

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (const char ch : path) {
    if (ch == '.') {
      parts.push_back(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  parts.push_back(part);
  return parts;
}

std::vector<ConfigEdit> parse_edits(const std::string& file, MapReader edits) {
  std::vector<ConfigEdit> out;
  for (const std::string& config_file : edits.keys()) {
    if (config_file.empty() || config_file.front() == '/' ||
        config_file.find("..") != std::string::npos)
      edits.fail(config_file, "must name a file inside the configuration directory");
    MapReader keys = edits.map(config_file);
    for (const std::string& key : keys.keys()) {
      ConfigEdit e{config_file, split_path(key), keys.node(key), place_of(file, keys.node(key))};
      for (const std::string& part : e.path)
        if (part.empty()) keys.fail(key, "is not a key path (keys separated by single dots)");
      out.push_back(std::move(e));
    }
    keys.finish();
  }
  edits.finish();
  return out;
}

// Names end up as CSV cells and file names: letters, digits, '-', '_', '.'.
bool plain_name(const std::string& s) {
  return !s.empty() && s.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                           "0123456789-_.") == std::string::npos;
}

SweepFactor parse_factor(const std::string& file, const std::string& name, MapReader f) {
  SweepFactor factor{name, f.has("description") ? f.string("description") : "", {}};
  MapReader levels = f.map("levels");
  for (const std::string& level : levels.keys()) {
    if (!plain_name(level))
      levels.fail(level, "a level name may hold only letters, digits, '-', '_' and '.'");
    const YAML::Node n = levels.node(level);
    if (n.IsNull()) {
      factor.levels.push_back({level, {}});  // `name:` alone: the configuration as it is
    } else {
      factor.levels.push_back({level, parse_edits(file, levels.map(level))});
    }
  }
  levels.finish();
  if (factor.levels.size() < 2) f.fail("levels", "needs at least two levels");
  f.finish();
  return factor;
}

int factor_index(const SweepDesign& d, MapReader& m, const std::string& key,
                 const std::string& name) {
  for (std::size_t i = 0; i < d.factors.size(); ++i)
    if (d.factors[i].name == name) return static_cast<int>(i);
  m.fail(key, "names no factor '" + name + "'");
}

std::vector<std::string> name_list(MapReader& m, const std::string& key) {
  const YAML::Node n = m.node(key);
  std::vector<std::string> names;
  if (n.IsScalar()) {
    // "a*b*c", the usual notation of a generator.
    std::string part;
    for (const char ch : n.as<std::string>() + "*") {
      if (ch == '*') {
        if (part.empty()) m.fail(key, "is not a product of factor names (a*b*c)");
        names.push_back(part);
        part.clear();
      } else if (ch != ' ') {
        part += ch;
      }
    }
  } else if (n.IsSequence()) {
    for (const YAML::Node& e : n) names.push_back(e.as<std::string>());
  } else {
    m.fail(key, "must be a list of factor names or a product a*b*c");
  }
  return names;
}

void parse_fractional(SweepDesign& d, MapReader& m) {
  const int k = static_cast<int>(d.factors.size());
  d.generators.assign(k, {});
  std::vector<bool> placed(k, false);
  for (const std::string& name : name_list(m, "base")) {
    const int f = factor_index(d, m, "base", name);
    if (placed[f]) m.fail("base", "names '" + name + "' twice");
    placed[f] = true;
    d.base.push_back(f);
  }
  if (d.base.empty() || d.base.size() > 12) m.fail("base", "needs 1 to 12 base factors");
  MapReader gens = m.map("generators");
  for (const std::string& name : gens.keys()) {
    const int f = factor_index(d, gens, name, name);
    if (placed[f]) gens.fail(name, "is a base factor or already generated");
    placed[f] = true;
    for (const std::string& b : name_list(gens, name)) {
      const int g = factor_index(d, gens, name, b);
      if (std::find(d.base.begin(), d.base.end(), g) == d.base.end())
        gens.fail(name, "'" + b + "' is not a base factor");
      if (std::find(d.generators[f].begin(), d.generators[f].end(), g) != d.generators[f].end())
        gens.fail(name, "names '" + b + "' twice");
      d.generators[f].push_back(g);
    }
  }
  gens.finish();
  for (int f = 0; f < k; ++f) {
    if (!placed[f]) m.fail("generators", "has no generator for factor '" + d.factors[f].name + "'");
    if (d.factors[f].levels.size() != 2)
      m.fail("kind", "fractional designs need two-level factors; '" + d.factors[f].name + "' has " +
                         std::to_string(d.factors[f].levels.size()));
  }
  d.resolution = design_resolution(k, d.base, d.generators);
  const int wanted = m.integer("resolution", 3, 64);
  if (d.resolution < wanted)
    m.fail("resolution", "asks for " + std::to_string(wanted) + ", but these generators give " +
                             std::to_string(d.resolution));
  // Standard order: the first base factor changes fastest.
  const std::size_t runs = std::size_t{1} << d.base.size();
  for (std::size_t r = 0; r < runs; ++r) {
    std::vector<int> coded(k, 0);
    for (std::size_t b = 0; b < d.base.size(); ++b) coded[d.base[b]] = (r >> b) & 1 ? 1 : -1;
    for (int f = 0; f < k; ++f) {
      if (d.generators[f].empty()) continue;
      int product = 1;
      for (const int g : d.generators[f]) product *= coded[g];
      coded[f] = product;
    }
    std::vector<int> cell(k);
    for (int f = 0; f < k; ++f) cell[f] = coded[f] > 0 ? 1 : 0;
    d.cells.push_back(std::move(cell));
  }
}

// The full factorial's cells, or "" with `why` set when it is too large.
bool full_cells(SweepDesign& d, std::string& why) {
  std::size_t runs = 1;
  for (const SweepFactor& f : d.factors) {
    runs *= f.levels.size();
    if (runs > kMaxCells) {
      why = "the full factorial has more than 4096 cells";
      return false;
    }
  }
  d.cells.clear();
  for (std::size_t r = 0; r < runs; ++r) {
    std::vector<int> cell;
    std::size_t rest = r;
    for (const SweepFactor& f : d.factors) {
      cell.push_back(static_cast<int>(rest % f.levels.size()));
      rest /= f.levels.size();
    }
    d.cells.push_back(std::move(cell));
  }
  return true;
}

void one_at_a_time_cells(SweepDesign& d) {
  d.cells.assign(1, std::vector<int>(d.factors.size(), 0));
  for (std::size_t f = 0; f < d.factors.size(); ++f)
    for (std::size_t l = 1; l < d.factors[f].levels.size(); ++l) {
      std::vector<int> cell(d.factors.size(), 0);
      cell[f] = static_cast<int>(l);
      d.cells.push_back(std::move(cell));
    }
}

void parse_full(SweepDesign& d, MapReader& m) {
  std::string why;
  if (!full_cells(d, why)) m.fail("kind", why);
}

}  // namespace

int design_resolution(int factor_count, const std::vector<int>& base,
                      const std::vector<std::vector<int>>& generators) {
  // Each generated factor f = product of its base factors gives the word
  // f * product = I; the defining relation is every product of such words.
  std::vector<std::uint64_t> words;
  for (int f = 0; f < factor_count; ++f) {
    if (generators[f].empty()) continue;
    std::uint64_t w = std::uint64_t{1} << f;
    for (const int g : generators[f]) w ^= std::uint64_t{1} << g;
    words.push_back(w);
  }
  (void)base;
  if (words.empty()) return 64;  // a full factorial: no word at all
  if (words.size() > 20) return 0;
  int shortest = 64;
  for (std::uint64_t subset = 1; subset < (std::uint64_t{1} << words.size()); ++subset) {
    std::uint64_t w = 0;
    for (std::size_t i = 0; i < words.size(); ++i)
      if (subset >> i & 1) w ^= words[i];
    shortest = std::min(shortest, std::popcount(w));
  }
  return shortest;
}

SweepDesign parse_sweep_design(const std::string& name, const std::string& text) {
  SweepDesign d;
  d.file = name;
  d.text = text;
  MapReader root(name, parse_yaml(name, text), "");
  {
    MapReader s = root.map("sweep");
    d.description = s.has("description") ? s.string("description") : "";
    d.pipeline = s.choice("experiment", kSweepPipelineNames);
    d.scale = s.string("scale");
    s.finish();
  }
  {
    MapReader factors = root.map("factors");
    for (const std::string& f : factors.keys()) {
      if (!plain_name(f) || f.find(':') != std::string::npos)
        factors.fail(f, "a factor name may hold only letters, digits, '-', '_' and '.'");
    }
    for (const std::string& f : factors.keys())
      d.factors.push_back(parse_factor(name, f, factors.map(f)));
    factors.finish();
    if (d.factors.empty() || d.factors.size() > 63) factors.fail_here("needs 1 to 63 factors");
  }
  {
    MapReader m = root.map("design");
    d.kind = d.declared = m.choice("kind", kDesignKindNames);
    switch (d.kind) {
      case DesignKind::kFull:
        parse_full(d, m);
        break;
      case DesignKind::kFractional:
        parse_fractional(d, m);
        break;
      case DesignKind::kOneAtATime:
        one_at_a_time_cells(d);
        break;
      case DesignKind::kGiven:
        m.fail("kind",
               "given cells come from the command line (sweep --levels), not a design file");
    }
    m.finish();
  }
  root.finish();
  return d;
}

SweepDesign load_sweep_design(const std::string& path) {
  return parse_sweep_design(path, read_text_file(path));
}

void replan_sweep_design(SweepDesign& design, DesignKind kind) {
  std::string why;
  switch (kind) {
    case DesignKind::kFull:
      if (!full_cells(design, why)) throw InputError("--plan full: " + why);
      break;
    case DesignKind::kOneAtATime:
      one_at_a_time_cells(design);
      break;
    case DesignKind::kFractional:
      throw InputError("--plan fractional: a fractional design's generators live in its file");
    case DesignKind::kGiven:
      throw InputError("--plan given: the cells are given with --levels");
  }
  design.kind = kind;
  design.base.clear();
  design.generators.assign(design.factors.size(), {});
  design.resolution = 0;
}

void plan_given_cells(SweepDesign& design, const std::vector<std::string>& cells) {
  if (cells.empty()) throw InputError("--levels: no cell given");
  std::vector<std::vector<int>> given;
  for (const std::string& text : cells) {
    const std::string where = "--levels '" + text + "': ";
    std::vector<int> cell(design.factors.size(), 0);
    std::vector<bool> named(design.factors.size(), false);
    if (text != "base") {
      std::size_t at = 0;
      while (at <= text.size()) {
        std::size_t end = text.find(',', at);
        if (end == std::string::npos) end = text.size();
        const std::string part = text.substr(at, end - at);
        const std::size_t eq = part.find('=');
        if (eq == std::string::npos)
          throw InputError(where + "expected factor=level[,factor=level...] or base, not '" + part +
                           "'");
        const std::string factor = part.substr(0, eq), level = part.substr(eq + 1);
        std::size_t f = 0;
        while (f < design.factors.size() && design.factors[f].name != factor) ++f;
        if (f == design.factors.size())
          throw InputError(where + design.file + " has no factor '" + factor + "'");
        if (named[f]) throw InputError(where + "factor '" + factor + "' is named twice");
        named[f] = true;
        const std::vector<FactorLevel>& levels = design.factors[f].levels;
        std::size_t l = 0;
        while (l < levels.size() && levels[l].name != level) ++l;
        if (l == levels.size()) {
          std::string known;
          for (const FactorLevel& v : levels) known += (known.empty() ? "" : ", ") + v.name;
          throw InputError(where + "factor '" + factor + "' has no level '" + level +
                           "' (its levels: " + known + ")");
        }
        cell[f] = static_cast<int>(l);
        at = end + 1;
      }
    }
    if (std::find(given.begin(), given.end(), cell) != given.end())
      throw InputError(where + "gives a cell given before");
    given.push_back(std::move(cell));
  }
  design.cells = std::move(given);
  design.kind = DesignKind::kGiven;
  design.base.clear();
  design.generators.assign(design.factors.size(), {});
  design.resolution = 0;
}

std::string levels_of(const SweepDesign& design, const std::vector<int>& cell,
                      const char* separator) {
  std::string s;
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (cell[f] != 0)
      s += (s.empty() ? "" : separator) + design.factors[f].name + "=" +
           design.factors[f].levels[cell[f]].name;
  return s;
}

int changed_factor(const SweepDesign& design, int cell) {
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.cells[cell][f] != 0) return static_cast<int>(f);
  return -1;
}

int coded_level(const SweepDesign& design, int cell, int f) {
  return design.cells[cell][f] == 0 ? -1 : 1;
}

std::string cell_name(int cell) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "cell-%02d", cell + 1);
  return buf;
}

}  // namespace micro3d
