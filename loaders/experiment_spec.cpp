#include "loaders/experiment_spec.hpp"

#include <filesystem>

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {

const char* placements_name(Placements p) {
  switch (p) {
    case Placements::kEveryGeneration:
      return "every-generation";
    case Placements::kShared:
      return "shared";
    case Placements::kOnce:
      break;
  }
  return "once";
}

namespace {

std::string resolve_against(const std::string& file, const std::string& p) {
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  return std::filesystem::path(p).is_absolute() ? p : (base / p).lexically_normal().string();
}

}  // namespace

ExperimentSpec load_experiment(const std::string& path) {
  MapReader root(path, load_yaml_file(path), "");
  ExperimentSpec e;
  e.file = path;
  auto resolve = [&](const std::string& p) { return resolve_against(path, p); };
  {
    MapReader x = root.map("experiment");
    e.name = x.string("name");
    if (x.has("description")) e.description = x.string("description");
    e.evolving_side = x.choice("evolving_side", {"player", "opponent"}) == "player" ? 0 : 1;
    YAML::Node list = x.node("scenarios");
    if (!list.IsSequence() || list.size() == 0)
      x.fail("scenarios", "expected a list of scenario names");
    for (const auto& item : list) {
      if (!item.IsScalar()) x.fail("scenarios", "expected a list of scenario names");
      e.scenarios.push_back(item.Scalar());
    }
    YAML::Node fixed = x.node("fixed_controller");
    if (fixed.IsScalar()) {
      if (fixed.Scalar() != "baseline")
        x.fail("fixed_controller",
               "expected baseline, {params: FILE}, {chromosome: BITS} or {front: FILE, member: M} "
               "(each with an optional label)");
      e.fixed.kind = FixedController::Kind::kBaseline;
    } else {
      MapReader f = x.map("fixed_controller");
      if (f.has("params")) {
        e.fixed.kind = FixedController::Kind::kParams;
        e.fixed.path = resolve(f.string("params"));
      } else if (f.has("chromosome")) {
        e.fixed.kind = FixedController::Kind::kChromosome;
        e.fixed.bits = f.string("chromosome");
      } else if (f.has("front")) {
        e.fixed.kind = FixedController::Kind::kFront;
        e.fixed.path = resolve(f.string("front"));
        e.fixed.member = f.string("member");
      } else {
        f.fail_here("expected one of params, chromosome, front");
      }
      if (f.has("label")) e.fixed.label = f.string("label");
      f.finish();
    }
    const std::string placements =
        x.choice("placements",
                 {placements_name(Placements::kOnce), placements_name(Placements::kEveryGeneration),
                  placements_name(Placements::kShared)});
    for (Placements p : {Placements::kOnce, Placements::kEveryGeneration, Placements::kShared})
      if (placements == placements_name(p)) e.placements = p;
    if (e.placements == Placements::kShared)
      e.placement_seed = static_cast<std::uint64_t>(x.integer("placement_seed", 0, 2147483647));
    else if (x.has("placement_seed"))
      x.fail("placement_seed",
             "only with placements: shared (the others derive from the run's seed)");
    e.tick_limit = x.has("tick_limit") ? x.integer("tick_limit", 1, 100000000) : 0;
    x.finish();
  }
  {
    MapReader ga = root.map("ga");
    e.population = ga.integer("population", 2, 1000000);
    e.generations = ga.integer("generations", 1, 1000000);
    e.crossover_probability = ga.number("crossover_probability", 0, 1);
    e.mutation_probability = ga.number("mutation_probability", 0, 1);
    ga.finish();
  }
  root.finish();
  return e;
}

const char* chain_name(OpponentChain c) {
  return name_of(kOpponentChainNames, c).data();  // the table's names are literals
}

OpponentChain parse_chain(const std::string& name, const std::string& what) {
  if (const auto c = value_named(kOpponentChainNames, name)) return *c;
  throw InputError(what + " '" + name + "': expected " + name_list(kOpponentChainNames));
}

PaperSettings load_paper_settings(const std::string& path) {
  MapReader root(path, load_yaml_file(path), "");
  PaperSettings s;
  s.file = path;
  MapReader paper = root.map("paper");
  s.statistics_seed = static_cast<std::uint64_t>(paper.integer("statistics_seed", 0, 2147483647));
  MapReader scales = paper.map("scales");
  for (const std::string& name : scales.keys()) {
    MapReader x = scales.map(name);
    PaperScale scale;
    scale.name = name;
    scale.experiment_file = resolve_against(path, x.string("experiment"));
    scale.chain = x.choice("chain", kOpponentChainNames);
    scale.seeds = x.integer("seeds", 1, 99);  // two digits in the run directories' names
    scale.random_chromosomes = x.integer("random_chromosomes", 1, 10000000);
    scale.random_scenarios = x.integer("random_scenarios", 1, 100000);
    scale.plot_every = x.integer("plot_every", 1, 1000000);
    x.finish();
    s.scales.push_back(scale);
  }
  if (s.scales.empty()) scales.fail_here("expected at least one scale");
  scales.finish();
  paper.finish();
  root.finish();
  return s;
}

const PaperScale& find_paper_scale(const PaperSettings& settings, const std::string& name) {
  std::string names;
  for (const PaperScale& s : settings.scales) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError("--scale '" + name + "': " + settings.file + " has " + names);
}

}  // namespace micro3d
