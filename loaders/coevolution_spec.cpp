#include "loaders/coevolution_spec.hpp"

#include <algorithm>

#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

CoevolutionSideSpec read_side(MapReader& populations, const std::string& name) {
  MapReader x = populations.map(name);
  CoevolutionSideSpec s;
  s.population = x.integer("population", 2, 1000000);
  s.crossover_probability = x.number("crossover_probability", 0, 1);
  s.mutation_probability = x.number("mutation_probability", 0, 1);
  x.finish();
  return s;
}

}  // namespace

CoevolutionSpec load_coevolution(const std::string& path) {
  MapReader root(path, load_yaml_file(path), "");
  CoevolutionSpec c;
  c.file = path;
  {
    MapReader x = root.map("coevolution");
    c.name = x.string("name");
    if (x.has("description")) c.description = x.string("description");
    YAML::Node list = x.node("scenarios");
    if (!list.IsSequence() || list.size() == 0)
      x.fail("scenarios", "expected a list of scenario names");
    for (const auto& item : list) {
      if (!item.IsScalar()) x.fail("scenarios", "expected a list of scenario names");
      c.scenarios.push_back(item.Scalar());
    }
    const std::string placements =
        x.choice("placements",
                 {placements_name(Placements::kOnce), placements_name(Placements::kEveryGeneration),
                  placements_name(Placements::kShared)});
    for (Placements p : {Placements::kOnce, Placements::kEveryGeneration, Placements::kShared})
      if (placements == placements_name(p)) c.placements = p;
    if (c.placements == Placements::kShared)
      c.placement_seed = static_cast<std::uint64_t>(x.integer("placement_seed", 0, 2147483647));
    else if (x.has("placement_seed"))
      x.fail("placement_seed",
             "only with placements: shared (the others derive from the run's seed)");
    c.tick_limit = x.has("tick_limit") ? x.integer("tick_limit", 1, 100000000) : 0;
    c.generations = x.integer("generations", 1, 1000000);
    x.finish();
  }
  {
    MapReader p = root.map("populations");
    c.sides[0] = read_side(p, "player");
    c.sides[1] = read_side(p, "opponent");
    p.finish();
  }
  {
    MapReader o = root.map("opponents");
    c.sample = o.integer("sample", 0, 1000000);
    c.sampling = *value_named(kOpponentSamplingNames,
                              o.choice("sampling", names_of(kOpponentSamplingNames)));
    c.hall_of_fame = o.integer("hall_of_fame", 0, 1000000);
    c.hall_of_fame_choice = *value_named(
        kHallOfFameDrawNames, o.choice("hall_of_fame_choice", names_of(kHallOfFameDrawNames)));
    if (c.sample + c.hall_of_fame < 1)
      o.fail("sample", "sample + hall_of_fame must be at least 1 (each side needs an opponent)");
    const int smaller = std::min(c.sides[0].population, c.sides[1].population);
    if (c.sample + c.hall_of_fame > smaller)
      o.fail("sample", "sample + hall_of_fame (" + std::to_string(c.sample + c.hall_of_fame) +
                           ") exceeds the smaller population (" + std::to_string(smaller) +
                           "), which generation 0 draws all of them from");
    o.finish();
  }
  root.finish();
  return c;
}

}  // namespace micro3d
