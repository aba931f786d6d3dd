#include "app/simulate_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <span>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "loaders/sim_config.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "sim/chromosome.hpp"
#include "sim/skirmish.hpp"

namespace micro3d {
namespace {

struct SimulateOptions {
  std::string config_dir;
  std::string scenario;
  std::uint64_t seed = 1;
  std::string chromosome;
  std::string params;
  std::string opponent;
  int ticks = 0;
  bool json = false;
  std::string record;
};

std::string side_units(const SkirmishModel& model, const ScenarioSpec& sc, int side) {
  std::string text;
  for (const auto& g : sc.groups) {
    if (g.side != side) continue;
    if (!text.empty()) text += " + ";
    text += std::to_string(g.count) + " " + model.types[g.unit_type].name;
  }
  return text;
}

// The target rule of each block: "influence-map", or per type for mixed sides
// ("FVulture: influence-map, FZealot: nearest-enemy").
std::string controller_summary(const SkirmishModel& model, int side) {
  const auto& blocks = model.controllers[side].blocks;
  if (blocks.size() == 1) return std::string(target_rule_name(blocks[0].params.target));
  std::string text;
  for (const TypeBlock& b : blocks) {
    if (!text.empty()) text += ", ";
    text +=
        (b.unit_type == kEveryType ? std::string("every type") : model.types[b.unit_type].name) +
        ": " + std::string(target_rule_name(b.params.target));
  }
  return text;
}

void print_outcome(const SimulateOptions& opt, const SkirmishModel& model, const ScenarioSpec& sc,
                   const Outcome& o) {
  const char* side_names[] = {"player", "opponent"};
  if (opt.json) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["seed"] = opt.seed;
    j["ticks"] = o.ticks;
    j["seconds"] = o.ticks * model.world.dt;
    j["winner"] = o.winner < 0 ? nlohmann::json(nullptr) : nlohmann::json(side_names[o.winner]);
    for (int side = 0; side < kSideCount; ++side) {
      nlohmann::json s;
      s["units"] = o.units[side];
      s["alive"] = o.alive[side];
      s["kills"] = o.units[1 - side] - o.alive[1 - side];
      s["damage_dealt"] = o.damage_dealt[side];
      s["total_hp"] = o.total_hp[side];
      s["controller"] = controller_summary(model, side);
      j[side_names[side]] = s;
    }
    j["damage_done"] = o.damage_done;
    j["survival"] = o.survival;
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("scenario %s, seed %llu: %d ticks (%.1f s), %s\n", sc.name.c_str(),
              static_cast<unsigned long long>(opt.seed), o.ticks, o.ticks * model.world.dt,
              o.winner < 0 ? "no winner" : (std::string(side_names[o.winner]) + " wins").c_str());
  for (int side = 0; side < kSideCount; ++side) {
    std::printf("  %-8s %-14s alive %3d/%-3d  kills %3d  damage dealt %8.1f\n", side_names[side],
                side_units(model, sc, side).c_str(), o.alive[side], o.units[side],
                o.units[1 - side] - o.alive[1 - side], o.damage_dealt[side]);
  }
  std::printf("  damage done %.4f  survival %.4f\n", o.damage_done, o.survival);
}

void run_simulate(const SimulateOptions& opt) {
  const SimConfig config = load_sim_config(resolve_config_dir(opt.config_dir));
  const ScenarioSpec& scenario = find_scenario(config, opt.scenario);
  const std::array<ControllerSource, kSideCount> controllers =
      skirmish_controllers(config, scenario, opt.chromosome, opt.params, opt.opponent);
  if (!opt.record.empty()) require_writable_location(opt.record);
  const SkirmishSetup setup =
      setup_from_config(config, opt.scenario, opt.seed, opt.ticks, controllers);
  const PreparedSkirmish p = prepare(setup, config.dir);
  std::unique_ptr<ReplayRecorder> recorder;
  if (!opt.record.empty())
    recorder = std::make_unique<ReplayRecorder>(opt.record, metadata_of(setup));
  const Outcome o = run_skirmish(p.model, p.scenario, p.seed, recorder.get());
  print_outcome(opt, p.model, p.scenario, o);
}

}  // namespace

void register_simulate_command(CLI::App& parent) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "simulate",
      "Run one skirmish: the player (default: the baseline AI) against the baseline opponent");
  cmd->add_option("--scenario", opt->scenario, "Scenario name from scenarios.yaml")->required();
  cmd->add_option("--seed", opt->seed, "Seed of the unit placement")
      ->capture_default_str()
      ->check(seed_validator());
  auto* chromo = cmd->add_option(
      "--chromosome", opt->chromosome,
      "The player's controller as a 0/1 string: " + std::to_string(kChromosomeBits) +
          " characters, one such block per unit type for a mixed side (in the order the "
          "scenario lists the side's types)");
  cmd->add_option("--params", opt->params, "The player's controller as a parameter file (YAML)")
      ->excludes(chromo);
  cmd->add_option("--opponent", opt->opponent,
                  "The opponent's parameter file (default: baseline.yaml)");
  cmd->add_option("--ticks", opt->ticks, "Tick limit (default: world.yaml's tick_limit)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_flag("--json", opt->json, "Print the outcome as one JSON object");
  cmd->add_option("--record", opt->record, "Write the skirmish's replay to this file (.m3r)");
  add_config_dir_option(*cmd, opt->config_dir);
  cmd->callback([opt] { run_simulate(*opt); });
}

}  // namespace micro3d
