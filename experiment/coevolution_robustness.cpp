#include "experiment/coevolution_robustness.hpp"

#include <stdexcept>

#include "base/atomic_file.hpp"
#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "experiment/stage_counting.hpp"
#include "experiment/stage_fronts.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

const char* const kHeader =
    "group,evaluated,evaluated_kind,side,opponent,opponent_kind,trained_against,scenarios,"
    "skirmishes,damage_done,survival";

// A controller of the table: a name and a genome, or the baseline.
struct Player {
  std::string name;
  ControllerOrigin kind;
  Genome genome;  // empty: the baseline
};

// One cell to score: `evaluated` on `side` against `opponent`.
struct Match {
  std::string group;
  const Player* evaluated = nullptr;
  int side = 0;
  const Player* opponent = nullptr;
  bool trained_against = false;
};

// The co-evolution's scenarios, placements and tick limit, `side` evolving
// against the fixed `opponent`.
ExperimentSpec match_experiment(const CoevolutionSpec& co, int side, const Player& opponent) {
  ExperimentSpec e;
  e.file = co.file;
  e.name = "robustness";
  e.evolving_side = side;
  e.scenarios = co.scenarios;
  if (!opponent.genome.empty()) {
    e.fixed.kind = FixedController::Kind::kChromosome;
    e.fixed.bits = bits_to_string(opponent.genome);
  }
  e.placements = co.placements;
  e.placement_seed = co.placement_seed;
  e.tick_limit = co.tick_limit;
  return e;
}

RobustnessRow score(const CoevolutionContext& c, const CoevolutionSpec& co, std::uint64_t run_seed,
                    const Match& m, int random_scenarios, StageWork& work) {
  const ExperimentSpec e = match_experiment(co, m.side, *m.opponent);
  const std::uint64_t seed = random_scenarios > 0 ? c.settings.statistics_seed : run_seed;
  const std::unique_ptr<MicroProblem> scored = make_micro_problem(
      c.sim, evaluation_problem_spec(c.sim, e, random_scenarios, seed, c.threads));
  MicroProblem& problem = *scored;
  std::vector<double> out(2);
  const std::vector<Genome> genomes{m.evaluated->genome};
  evaluate_counted(problem, genomes, 0, out, Work::kRobustnessSkirmishes, work);
  RobustnessRow r;
  r.group = m.group;
  r.evaluated = m.evaluated->name;
  r.evaluated_kind = m.evaluated->kind;
  r.side = m.side;
  r.opponent = m.opponent->name;
  r.opponent_kind = m.opponent->kind;
  r.trained_against = m.trained_against;
  r.scenarios = random_scenarios > 0 ? "random:" + std::to_string(random_scenarios) : "training";
  r.skirmishes = static_cast<int>(problem.spec().scenarios.size());
  r.damage_done = out[0];
  r.survival = out[1];
  return r;
}

std::string champion_name(const std::string& what, int seed, const Champion& ch) {
  return "co-evolved " + what + " seed " + std::to_string(seed) + " champion (id " +
         std::to_string(ch.member.id) + " of generation " + std::to_string(ch.generation) + ")";
}

Player one_sided(const fs::path& run, const std::string& what) {
  const std::string name = "runs/" + run.filename().string() + "/front.csv";
  const Individual m = front_member(read_front(run / "front.csv"), name, "most-damage-done");
  return {"one-sided " + what + " (" + name + " most damage done; id " + std::to_string(m.id) + ")",
          ControllerOrigin::kOneSided, m.genome};
}

void write_robustness(const CoevolutionContext& c, StageWork& work) {
  c.say("robustness table");
  const Player baseline_v{"baseline FVultures", ControllerOrigin::kBaseline, {}};
  const Player baseline_z{"baseline FZealots", ControllerOrigin::kBaseline, {}};
  const Player baseline_mix{"baseline mix", ControllerOrigin::kBaseline, {}};
  const Player one_v = one_sided(c.vulture_run(), "FVultures");
  const Player one_z = one_sided(c.zealot_run(), "FZealots");
  const Player one_mix = one_sided(c.mixed_reference_run(), "mixed player");
  std::vector<RobustnessRow> rows;
  const int n = c.scale.random_scenarios;
  auto both = [&](const CoevolutionSpec& co, std::uint64_t seed, const Match& m) {
    rows.push_back(score(c, co, seed, m, 0, work));
    rows.push_back(score(c, co, seed, m, n, work));
  };
  const std::string vz = "vultures-zealots";
  // The one-sided references against their training opponents and each other.
  both(c.coevolution, 1, {vz, &one_v, 0, &baseline_z, true});
  both(c.coevolution, 1, {vz, &one_v, 0, &one_z, false});
  both(c.coevolution, 1, {vz, &one_z, 1, &baseline_v, false});
  both(c.coevolution, 1, {vz, &one_z, 1, &one_v, true});
  for (int seed = 1; seed <= c.scale.seeds; ++seed) {
    const CoevolutionResult r = read_coevolution_result(c, c.coevolution_run(seed));
    const Player co_v{champion_name("FVultures", seed, r.final_champion(0)),
                      ControllerOrigin::kCoevolved, r.final_champion(0).member.genome};
    const Player co_z{champion_name("FZealots", seed, r.final_champion(1)),
                      ControllerOrigin::kCoevolved, r.final_champion(1).member.genome};
    both(r.spec, r.seed, {vz, &co_v, 0, &baseline_z, false});
    both(r.spec, r.seed, {vz, &co_v, 0, &one_z, false});
    both(r.spec, r.seed, {vz, &co_v, 0, &co_z, true});
    both(r.spec, r.seed, {vz, &one_v, 0, &co_z, false});
    both(r.spec, r.seed, {vz, &co_z, 1, &baseline_v, false});
    both(r.spec, r.seed, {vz, &co_z, 1, &one_v, false});
    both(r.spec, r.seed, {vz, &one_z, 1, &co_v, false});
  }
  // Mixed sides: no 'random' scenario of that composition, the training
  // scenarios only. The one-sided mixed member is a player's genome; its
  // blocks follow the same composition on the opponent's side.
  const CoevolutionResult m = read_coevolution_result(c, c.mixed_run());
  const Player co_p{champion_name("mixed player", 1, m.final_champion(0)),
                    ControllerOrigin::kCoevolved, m.final_champion(0).member.genome};
  const Player co_o{champion_name("mixed opponent", 1, m.final_champion(1)),
                    ControllerOrigin::kCoevolved, m.final_champion(1).member.genome};
  const std::string mx = "mixed";
  for (const Match& match : std::vector<Match>{{mx, &one_mix, 0, &baseline_mix, true},
                                               {mx, &one_mix, 0, &co_o, false},
                                               {mx, &co_p, 0, &baseline_mix, false},
                                               {mx, &co_p, 0, &one_mix, false},
                                               {mx, &co_p, 0, &co_o, true},
                                               {mx, &co_o, 1, &baseline_mix, false},
                                               {mx, &co_o, 1, &one_mix, false}})
    rows.push_back(score(c, m.spec, m.seed, match, 0, work));
  write_file_atomically((c.out / "robustness.csv").string(), robustness_csv(rows));
}

}  // namespace

std::string robustness_csv(const std::vector<RobustnessRow>& rows) {
  std::string out = std::string(kHeader) + "\n";
  for (const RobustnessRow& r : rows) {
    for (const std::string* text : {&r.group, &r.evaluated, &r.opponent, &r.scenarios})
      if (text->find_first_of(",\"\n") != std::string::npos)
        throw std::logic_error("robustness.csv: a text with a comma: " + *text);
    out += r.group + "," + r.evaluated + "," +
           std::string(name_of(kControllerOriginNames, r.evaluated_kind)) + "," +
           (r.side == 0 ? "player" : "opponent") + "," + r.opponent + "," +
           std::string(name_of(kControllerOriginNames, r.opponent_kind)) + "," +
           (r.trained_against ? "yes" : "no") + "," + r.scenarios + "," +
           std::to_string(r.skirmishes) + "," + exact_decimal(r.damage_done) + "," +
           exact_decimal(r.survival) + "\n";
  }
  return out;
}

std::vector<RobustnessRow> read_robustness_csv(const std::string& path) {
  std::vector<RobustnessRow> rows;
  read_csv_rows(
      path, split_csv_line(kHeader),
      [&](const std::vector<std::string>& f, const std::string& where) {
        RobustnessRow r;
        r.group = f[0];
        r.evaluated = f[1];
        auto origin = [&](const std::string& text, const char* column) {
          if (const auto o = value_named(kControllerOriginNames, text)) return *o;
          throw InputError(where + column + ": expected " + name_list(kControllerOriginNames));
        };
        r.evaluated_kind = origin(f[2], "evaluated_kind");
        if (f[3] != "player" && f[3] != "opponent")
          throw InputError(where + "side: expected player or opponent");
        r.side = f[3] == "player" ? 0 : 1;
        r.opponent = f[4];
        r.opponent_kind = origin(f[5], "opponent_kind");
        if (f[6] != "yes" && f[6] != "no") throw InputError(where + "trained_against: yes or no");
        r.trained_against = f[6] == "yes";
        r.scenarios = f[7];
        try {
          std::size_t used = 0;
          r.skirmishes = std::stoi(f[8], &used);
          if (used != f[8].size()) throw std::invalid_argument(f[8]);
          r.damage_done = std::stod(f[9], &used);
          if (used != f[9].size()) throw std::invalid_argument(f[9]);
          r.survival = std::stod(f[10], &used);
          if (used != f[10].size()) throw std::invalid_argument(f[10]);
        } catch (const std::exception&) {
          throw InputError(where + "skirmishes, damage_done and survival must be numbers");
        }
        rows.push_back(r);
      });
  return rows;
}

Stage robustness_stage(const CoevolutionContext& c) {
  Stage s{StageKind::kRobustness,
          "robustness",
          {c.settings.file},
          {c.out / "robustness.csv"},
          [&c](StageWork& work) { write_robustness(c, work); }};
  for (int seed = 1; seed <= c.scale.seeds; ++seed)
    s.inputs.push_back(c.coevolution_run(seed) / "checkpoint.json");
  s.inputs.push_back(c.mixed_run() / "checkpoint.json");
  for (const fs::path& run : {c.vulture_run(), c.zealot_run(), c.mixed_reference_run()})
    s.inputs.push_back(run / "front.csv");
  return s;
}

}  // namespace micro3d
