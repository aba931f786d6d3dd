#include "experiment/coevolution_settings.hpp"

#include <filesystem>

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

std::string resolve_against(const std::string& file, const std::string& p) {
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  return std::filesystem::path(p).is_absolute() ? p : (base / p).lexically_normal().string();
}

}  // namespace

CoevolutionExperimentSettings load_coevolution_experiment_settings(const std::string& path) {
  MapReader root(path, load_yaml_file(path), "");
  CoevolutionExperimentSettings s;
  s.file = path;
  MapReader top = root.map("coevolution_experiment");
  s.statistics_seed = static_cast<std::uint64_t>(top.integer("statistics_seed", 0, 2147483647));
  MapReader scales = top.map("scales");
  for (const std::string& name : scales.keys()) {
    MapReader x = scales.map(name);
    CoevolutionScale c;
    c.name = name;
    c.coevolution = resolve_against(path, x.string("coevolution"));
    c.seeds = x.integer("seeds", 1, 99);  // two digits in the run directories' names
    c.mixed = resolve_against(path, x.string("mixed"));
    c.vultures = resolve_against(path, x.string("vultures"));
    c.mixed_reference = resolve_against(path, x.string("mixed_reference"));
    c.random_scenarios = x.integer("random_scenarios", 1, 100000);
    c.measures_every = x.integer("measures_every", 1, 1000000);
    c.reel_every = x.integer("reel_every", 1, 1000000);
    c.reel_scenario = x.string("reel_scenario");
    x.finish();
    s.scales.push_back(c);
  }
  if (s.scales.empty()) scales.fail_here("expected at least one scale");
  scales.finish();
  top.finish();
  root.finish();
  return s;
}

const CoevolutionScale& find_coevolution_scale(const CoevolutionExperimentSettings& settings,
                                               const std::string& name) {
  std::string names;
  for (const CoevolutionScale& s : settings.scales) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError("--scale '" + name + "': " + settings.file + " has " + names);
}

}  // namespace micro3d
