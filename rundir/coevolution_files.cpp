#include "rundir/coevolution_files.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

using nlohmann::json;

std::string champion_header(const std::vector<std::string>& names) {
  std::string h = "generation,side,id";
  for (const auto& n : names) h.append(",").append(n);
  return h + ",genome\n";
}

void append_champion(std::string& out, int side, const Champion& c) {
  out.append(std::to_string(c.generation)).append(",").append(std::to_string(side));
  out.append(",").append(std::to_string(c.member.id));
  for (double v : c.member.objectives) out.append(",").append(exact_decimal(v));
  out.append(",").append(genome_to_bits(c.member.genome)).append("\n");
}

// Both sides' rows, by generation then side.
std::string champion_rows(const std::array<std::vector<Champion>, kGameSides>& lists,
                          const std::vector<std::string>& names) {
  std::vector<std::pair<int, const Champion*>> rows;
  for (int s = 0; s < kGameSides; ++s)
    for (const auto& c : lists[s]) rows.emplace_back(s, &c);
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.second->generation != b.second->generation
               ? a.second->generation < b.second->generation
               : a.first < b.first;
  });
  std::string out = champion_header(names);
  for (const auto& [side, c] : rows) append_champion(out, side, *c);
  return out;
}

json champion_json(const Champion& c) {
  return {{"generation", c.generation},
          {"id", c.member.id},
          {"genome", genome_to_bits(c.member.genome)},
          {"objectives", c.member.objectives}};
}

Champion champion_from(const json& j, const std::string& path, int bits, int m) {
  Champion c;
  c.generation = j.at("generation").get<int>();
  c.member.id = j.at("id").get<std::uint64_t>();
  if (!bits_to_genome(j.at("genome").get<std::string>(), c.member.genome) ||
      static_cast<int>(c.member.genome.size()) != bits)
    throw InputError(path + ": champion: genome of " + std::to_string(bits) + " bits expected");
  c.member.objectives = j.at("objectives").get<std::vector<double>>();
  if (static_cast<int>(c.member.objectives.size()) != m)
    throw InputError(path + ": champion: wrong number of objectives");
  return c;
}

}  // namespace

std::vector<OpponentRow> opponent_rows(const GenerationGames& games) {
  std::vector<OpponentRow> rows;
  for (int s = 0; s < kGameSides; ++s)
    for (const Opponent& o : games.opponents[s])
      rows.push_back({games.generation, s, o.member.id, o.source});
  return rows;
}

std::string champions_csv(const std::array<std::vector<Champion>, kGameSides>& champions,
                          const std::vector<std::string>& names) {
  return champion_rows(champions, names);
}

std::string hall_of_fame_csv(const std::array<std::vector<Champion>, kGameSides>& hall,
                             const std::vector<std::string>& names) {
  return champion_rows(hall, names);
}

std::string opponents_csv(const std::vector<OpponentRow>& rows) {
  std::string out = "generation,side,opponent_id,source\n";
  for (const auto& r : rows) {
    out.append(std::to_string(r.generation)).append(",").append(std::to_string(r.side));
    out.append(",").append(std::to_string(r.id)).append(",");
    out.append(name_of(kOpponentSourceNames, r.source)).append("\n");
  }
  return out;
}

std::string game_counts_csv(const std::vector<GameCount>& counts) {
  std::string out = "generation,games,distinct_games\n";
  for (const auto& c : counts) {
    out.append(std::to_string(c.generation)).append(",").append(std::to_string(c.games));
    out.append(",").append(std::to_string(c.distinct_games)).append("\n");
  }
  return out;
}

std::string games_csv(const GenerationGames& games, const std::vector<std::string>& names) {
  std::string out = "scenario,id0,id1";
  for (int s = 0; s < kGameSides; ++s)
    for (const auto& n : names) out.append(",").append(n).append("_").append(std::to_string(s));
  out.append("\n");
  for (const PlayedGame& g : games.games) {
    out.append(std::to_string(g.scenario)).append(",").append(std::to_string(g.ids[0]));
    out.append(",").append(std::to_string(g.ids[1]));
    for (int s = 0; s < kGameSides; ++s)
      for (double v : g.result.objectives[s]) out.append(",").append(exact_decimal(v));
    out.append("\n");
  }
  return out;
}

std::string games_file_name(int generation) {
  char name[32];
  std::snprintf(name, sizeof name, "games/gen-%03d.csv", generation);
  return name;
}

std::string coevolution_checkpoint_json(const CoevolutionCheckpoint& c) {
  json j;
  j["format"] = "micro3d-coevolution-checkpoint";
  j["version"] = 1;
  j["generation"] = c.snapshot.generation;
  for (auto w : c.snapshot.rng) j["rng"].push_back(std::to_string(w));
  for (int s = 0; s < kGameSides; ++s) {
    json side;
    side["engine"] = json::parse(checkpoint_json({c.snapshot.sides[s], c.history[s]}));
    side["champions"] = json::array();
    for (const auto& ch : c.snapshot.champions[s]) side["champions"].push_back(champion_json(ch));
    side["hall_of_fame"] = json::array();
    for (const auto& ch : c.snapshot.hall_of_fame[s])
      side["hall_of_fame"].push_back(champion_json(ch));
    side["beats"] = json::array();
    for (const auto& b : c.snapshot.beats[s])
      side["beats"].push_back({{"id", b.id}, {"beaten", b.beaten}});
    j["sides"].push_back(std::move(side));
  }
  j["opponents"] = json::array();
  for (const auto& o : c.opponents)
    j["opponents"].push_back({o.generation, o.side, o.id, name_of(kOpponentSourceNames, o.source)});
  j["counts"] = json::array();
  for (const auto& k : c.counts) j["counts"].push_back({k.generation, k.games, k.distinct_games});
  return j.dump() + "\n";
}

CoevolutionCheckpoint read_coevolution_checkpoint(const std::string& path,
                                                  const std::array<int, kGameSides>& bits, int m) {
  const std::string text = read_file(path);
  try {
    const json j = json::parse(text);
    if (j.at("format") != "micro3d-coevolution-checkpoint" || j.at("version") != 1)
      throw InputError(path + ": not a micro3d co-evolution checkpoint (format/version)");
    CoevolutionCheckpoint c;
    c.snapshot.generation = j.at("generation").get<int>();
    const auto& rng = j.at("rng");
    if (!rng.is_array() || rng.size() != 4) throw InputError(path + ": rng: expected 4 words");
    for (int k = 0; k < 4; ++k) {
      const std::string w = rng[k].get<std::string>();
      const auto r = std::from_chars(w.data(), w.data() + w.size(), c.snapshot.rng[k]);
      if (r.ec != std::errc() || r.ptr != w.data() + w.size())
        throw InputError(path + ": rng: bad word");
    }
    const auto& sides = j.at("sides");
    if (!sides.is_array() || sides.size() != kGameSides)
      throw InputError(path + ": sides: expected two");
    for (int s = 0; s < kGameSides; ++s) {
      const json& side = sides[s];
      const std::string where = path + ": sides[" + std::to_string(s) + "]";
      Checkpoint engine = parse_checkpoint(side.at("engine").dump(), where, bits[s], m);
      c.snapshot.sides[s] = std::move(engine.snapshot);
      c.history[s] = std::move(engine.history);
      if (c.snapshot.sides[s].generation != c.snapshot.generation)
        throw InputError(where + ": generation differs from the checkpoint's");
      for (const auto& ch : side.at("champions"))
        c.snapshot.champions[s].push_back(champion_from(ch, where, bits[s], m));
      for (const auto& ch : side.at("hall_of_fame"))
        c.snapshot.hall_of_fame[s].push_back(champion_from(ch, where, bits[s], m));
      for (const auto& b : side.at("beats"))
        c.snapshot.beats[s].push_back(
            {b.at("id").get<std::uint64_t>(), b.at("beaten").get<std::vector<std::uint64_t>>()});
      if (static_cast<int>(c.snapshot.champions[s].size()) != c.snapshot.generation + 1 ||
          c.snapshot.beats[s].size() != c.snapshot.sides[s].population.size())
        throw InputError(where + ": inconsistent checkpoint");
    }
    for (const auto& o : j.at("opponents")) {
      OpponentRow r;
      r.generation = o.at(0).get<int>();
      r.side = o.at(1).get<int>();
      r.id = o.at(2).get<std::uint64_t>();
      const auto source = value_named(kOpponentSourceNames, o.at(3).get<std::string>());
      if (!source || (r.side != 0 && r.side != 1)) throw InputError(path + ": opponents: bad row");
      r.source = *source;
      c.opponents.push_back(r);
    }
    for (const auto& k : j.at("counts"))
      c.counts.push_back({k.at(0).get<int>(), k.at(1).get<int>(), k.at(2).get<int>()});
    return c;
  } catch (const json::exception& e) {
    throw InputError(path + ": malformed checkpoint: " + e.what());
  }
}

}  // namespace micro3d
