#include "tests/tiny_configs.hpp"

#include <gtest/gtest.h>

#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

namespace micro3d::test {

namespace fs = std::filesystem;

fs::path copy_configs(const std::string& name) {
  const fs::path configs = temp_path(name);
  fs::create_directories(configs);
  for (const char* f : {"world.yaml", "units.yaml", "scenarios.yaml", "baseline.yaml"})
    fs::copy_file(fs::path(MICRO3D_TEST_CONFIG_DIR) / f, configs / f);
  fs::copy(fs::path(MICRO3D_TEST_CONFIG_DIR) / "experiments", configs / "experiments");
  return configs;
}

std::string tiny_experiment_yaml(const std::string& name, const std::string& scenarios,
                                 int tick_limit) {
  return "experiment:\n  name: " + name + "\n  evolving_side: player\n  scenarios: [" + scenarios +
         "]\n  fixed_controller: baseline\n  placements: shared\n  placement_seed: 1\n"
         "  tick_limit: " +
         std::to_string(tick_limit) +
         "\nga:\n  population: 4\n  generations: 2\n"
         "  crossover_probability: 0.9\n  mutation_probability: 0.05\n";
}

std::string tiny_coevolution_yaml(const std::string& name, const std::string& scenarios) {
  return "coevolution:\n  name: " + name + "\n  scenarios: [" + scenarios +
         "]\n  placements: shared\n  placement_seed: 1\n  tick_limit: 120\n  generations: 3\n"
         "opponents:\n  sample: 1\n  sampling: shared\n  hall_of_fame: 1\n"
         "  hall_of_fame_choice: uniform\npopulations:\n"
         "  player: {population: 4, crossover_probability: 0.9, mutation_probability: 0.05}\n"
         "  opponent: {population: 4, crossover_probability: 0.9, mutation_probability: 0.05}\n";
}

std::string replace_scale(const std::string& settings, const std::string& marker,
                          const std::string& scale) {
  const std::size_t at = settings.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return settings.substr(0, at) + scale;
}

fs::path tiny_coevolution_configs(const std::string& name) {
  const fs::path configs = copy_configs(name);
  const fs::path e = configs / "experiments";
  const std::string vz = "clump-vs-clump, vulture-cloud", mixed = "mixed-clumps";
  write_file(e / "tiny-coevolution.yaml", tiny_coevolution_yaml("tiny-coevolution", vz));
  write_file(e / "tiny-coevolution-mixed.yaml", tiny_coevolution_yaml("tiny-mixed", mixed));
  write_file(e / "tiny-vultures.yaml", tiny_experiment_yaml("tiny-vultures", vz, 120));
  write_file(e / "tiny-mixed.yaml", tiny_experiment_yaml("tiny-mixed-reference", mixed, 120));
  write_file(e / "coevolution-experiment.yaml",
             replace_scale(slurp(e / "coevolution-experiment.yaml"), "    quick:",
                           "    quick:\n      coevolution: tiny-coevolution.yaml\n      seeds: 2\n"
                           "      mixed: tiny-coevolution-mixed.yaml\n"
                           "      vultures: tiny-vultures.yaml\n"
                           "      mixed_reference: tiny-mixed.yaml\n      random_scenarios: 2\n"
                           "      measures_every: 1\n      reel_every: 2\n"
                           "      reel_scenario: vulture-cloud\n"));
  return configs;
}

}  // namespace micro3d::test
