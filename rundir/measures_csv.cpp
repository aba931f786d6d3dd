#include "rundir/measures_csv.hpp"

#include <charconv>
#include <cmath>

#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"

namespace micro3d {
namespace {

template <typename T>
T parse_cell(const std::string& cell, const std::string& column, const std::string& where) {
  T v{};
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size())
    throw InputError(where + column + ": '" + cell + "' is not a number");
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) throw InputError(where + column + ": '" + cell + "' is not finite");
  }
  return v;
}

std::vector<std::string> ciao_columns(const std::vector<std::string>& names) {
  std::vector<std::string> c{"generation0", "id0", "generation1", "id1"};
  for (int s = 0; s < 2; ++s)
    for (const auto& n : names) c.push_back(n + "_" + std::to_string(s));
  c.push_back("margin");
  c.push_back("winner");
  return c;
}

std::vector<std::string> master_columns(const std::vector<std::string>& names) {
  std::vector<std::string> c{"side", "generation", "id", "wins", "draws", "losses", "score"};
  for (const auto& n : names) c.push_back("mean_" + n);
  return c;
}

}  // namespace

std::string ciao_csv(const std::vector<ChampionGame>& games,
                     const std::vector<std::string>& names) {
  std::string out = csv_header(ciao_columns(names)) + "\n";
  for (const auto& g : games) {
    out.append(std::to_string(g.generations[0])).append(",").append(std::to_string(g.ids[0]));
    out.append(",").append(std::to_string(g.generations[1]));
    out.append(",").append(std::to_string(g.ids[1]));
    for (int s = 0; s < 2; ++s)
      for (double v : g.objectives[s]) out.append(",").append(exact_decimal(v));
    out.append(",").append(exact_decimal(g.margin)).append(",");
    out.append(std::to_string(g.winner)).append("\n");
  }
  return out;
}

std::vector<ChampionGame> read_ciao_csv(const std::string& path,
                                        const std::vector<std::string>& names) {
  const std::vector<std::string> columns = ciao_columns(names);
  const std::size_t m = names.size();
  std::vector<ChampionGame> games;
  read_csv_rows(
      path, columns, [&](const std::vector<std::string>& cells, const std::string& where) {
        ChampionGame g;
        for (int s = 0; s < 2; ++s) {
          g.generations[s] = parse_cell<int>(cells[2 * s], columns[2 * s], where);
          g.ids[s] = parse_cell<std::uint64_t>(cells[2 * s + 1], columns[2 * s + 1], where);
          for (std::size_t k = 0; k < m; ++k)
            g.objectives[s].push_back(
                parse_cell<double>(cells[4 + s * m + k], columns[4 + s * m + k], where));
        }
        g.margin = parse_cell<double>(cells[4 + 2 * m], "margin", where);
        g.winner = parse_cell<int>(cells[5 + 2 * m], "winner", where);
        if (g.winner < -1 || g.winner > 1) throw InputError(where + "winner: expected -1, 0 or 1");
        if (g.generations[0] < 0 || g.generations[1] < 0)
          throw InputError(where + "a generation is negative");
        games.push_back(std::move(g));
      });
  return games;
}

std::string master_tournament_csv(const std::vector<MasterScore>& scores,
                                  const std::vector<std::string>& names) {
  std::string out = csv_header(master_columns(names)) + "\n";
  for (const auto& s : scores) {
    out.append(std::to_string(s.side)).append(",").append(std::to_string(s.generation));
    out.append(",").append(std::to_string(s.id)).append(",").append(std::to_string(s.wins));
    out.append(",").append(std::to_string(s.draws)).append(",").append(std::to_string(s.losses));
    out.append(",").append(exact_decimal(s.score));
    for (double v : s.mean_objectives) out.append(",").append(exact_decimal(v));
    out.append("\n");
  }
  return out;
}

std::vector<MasterScore> read_master_tournament_csv(const std::string& path,
                                                    const std::vector<std::string>& names) {
  const std::vector<std::string> columns = master_columns(names);
  std::vector<MasterScore> scores;
  read_csv_rows(
      path, columns, [&](const std::vector<std::string>& cells, const std::string& where) {
        MasterScore s;
        s.side = parse_cell<int>(cells[0], "side", where);
        if (s.side != 0 && s.side != 1) throw InputError(where + "side: expected 0 or 1");
        s.generation = parse_cell<int>(cells[1], "generation", where);
        s.id = parse_cell<std::uint64_t>(cells[2], "id", where);
        s.wins = parse_cell<int>(cells[3], "wins", where);
        s.draws = parse_cell<int>(cells[4], "draws", where);
        s.losses = parse_cell<int>(cells[5], "losses", where);
        s.score = parse_cell<double>(cells[6], "score", where);
        for (std::size_t k = 0; k < names.size(); ++k)
          s.mean_objectives.push_back(parse_cell<double>(cells[7 + k], columns[7 + k], where));
        scores.push_back(std::move(s));
      });
  return scores;
}

}  // namespace micro3d
