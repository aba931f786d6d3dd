#include "rundir/run_files.hpp"

#include "rundir/run_directory.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "nsga2/pareto.hpp"

namespace micro3d {
namespace {

template <typename T>
bool parse_integer(const std::string& s, T& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

void write_file_if_changed(const std::string& path, const std::string& content) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    try {
      if (read_file(path) == content) return;
    } catch (const InputError&) {
      // Unreadable: write it afresh.
    }
  }
  write_file_atomically(path, content);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

GenerationRecord summarise(const Nsga2& ga, const std::vector<double>& reference, double seconds) {
  GenerationRecord r;
  r.generation = ga.generation();
  r.evaluations = ga.evaluations();
  r.seconds = seconds;
  const auto& pop = ga.population();
  const std::size_t m = pop.empty() ? 0 : pop.front().objectives.size();
  r.best.assign(m, -std::numeric_limits<double>::infinity());
  std::vector<double> front;
  for (const auto& ind : pop) {
    for (std::size_t k = 0; k < m; ++k) r.best[k] = std::max(r.best[k], ind.objectives[k]);
    if (ind.rank == 0) {
      ++r.front_size;
      front.insert(front.end(), ind.objectives.begin(), ind.objectives.end());
    }
  }
  if (m == 2) {
    const double ref[2] = {reference[0], reference[1]};
    r.hypervolume = hypervolume_2d(front, ref);
  }
  return r;
}

std::string generations_csv(const std::vector<GenerationRecord>& records,
                            const std::vector<std::string>& names) {
  std::string out = "generation,evaluations,hypervolume";
  for (const auto& n : names) out.append(",best_").append(n);
  out.append(",front_size,seconds\n");
  for (const auto& r : records) {
    out.append(std::to_string(r.generation)).append(",").append(std::to_string(r.evaluations));
    out.append(",").append(exact_decimal(r.hypervolume));
    for (double v : r.best) out.append(",").append(exact_decimal(v));
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", r.seconds);
    out.append(",").append(std::to_string(r.front_size)).append(",").append(seconds).append("\n");
  }
  return out;
}

std::string checkpoint_json(const Checkpoint& c) {
  nlohmann::json j;
  j["format"] = "micro3d-checkpoint";
  j["version"] = 1;
  const Nsga2::Snapshot& s = c.snapshot;
  j["generation"] = s.generation;
  j["next_id"] = s.next_id;
  j["evaluations"] = s.evaluations;
  // 64-bit words as decimal strings: JSON readers lose integers above 2^53.
  for (auto w : s.rng) j["rng"].push_back(std::to_string(w));
  for (const auto& ind : s.population) {
    j["population"].push_back(
        {{"id", ind.id}, {"genome", genome_to_bits(ind.genome)}, {"objectives", ind.objectives}});
  }
  for (const auto& r : c.history) {
    j["history"].push_back({{"generation", r.generation},
                            {"evaluations", r.evaluations},
                            {"hypervolume", r.hypervolume},
                            {"best", r.best},
                            {"front_size", r.front_size},
                            {"seconds", r.seconds}});
  }
  return j.dump() + "\n";
}

Checkpoint read_checkpoint(const std::string& path, int genome_bits, int objective_count) {
  return parse_checkpoint(read_file(path), path, genome_bits, objective_count);
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& path, int genome_bits,
                            int objective_count) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format") != "micro3d-checkpoint" || j.at("version") != 1)
      throw InputError(path + ": not a micro3d checkpoint (format/version)");
    Checkpoint c;
    Nsga2::Snapshot& s = c.snapshot;
    s.generation = j.at("generation").get<int>();
    s.next_id = j.at("next_id").get<std::uint64_t>();
    s.evaluations = j.at("evaluations").get<std::uint64_t>();
    const auto& rng = j.at("rng");
    if (!rng.is_array() || rng.size() != 4) throw InputError(path + ": rng: expected 4 words");
    for (int k = 0; k < 4; ++k) {
      if (!parse_integer(rng[k].get<std::string>(), s.rng[k]))
        throw InputError(path + ": rng: bad word");
    }
    for (const auto& p : j.at("population")) {
      Individual ind;
      ind.id = p.at("id").get<std::uint64_t>();
      if (!bits_to_genome(p.at("genome").get<std::string>(), ind.genome) ||
          static_cast<int>(ind.genome.size()) != genome_bits)
        throw InputError(path + ": population: genome of " + std::to_string(genome_bits) +
                         " bits expected");
      ind.objectives = p.at("objectives").get<std::vector<double>>();
      if (static_cast<int>(ind.objectives.size()) != objective_count)
        throw InputError(path + ": population: wrong number of objectives");
      s.population.push_back(std::move(ind));
    }
    for (const auto& h : j.at("history")) {
      GenerationRecord r;
      r.generation = h.at("generation").get<int>();
      r.evaluations = h.at("evaluations").get<std::uint64_t>();
      r.hypervolume = h.at("hypervolume").get<double>();
      r.best = h.at("best").get<std::vector<double>>();
      r.front_size = h.at("front_size").get<int>();
      r.seconds = h.at("seconds").get<double>();
      c.history.push_back(std::move(r));
    }
    if (s.population.empty() || c.history.empty() || c.history.back().generation != s.generation)
      throw InputError(path + ": inconsistent checkpoint");
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed checkpoint: " + e.what());
  }
}

}  // namespace micro3d
