#include "app/replay_command.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "app/output_file.hpp"
#include "base/input_error.hpp"
#include "recorder/replay_verify.hpp"
#include "replays/behaviour.hpp"
#include "replays/behaviour_summary.hpp"
#include "replays/replay_reader.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {
namespace {

using replay::Replay;

struct ReplayOptions {
  std::string file;
  std::vector<std::string> paths;  // summary: directories of replays or replay files
  bool json = false;
  bool csv = false;
  std::string out;
};

int side_shots(const Replay& r, int side) {
  int n = 0;
  for (const auto& s : r.shots) n += r.meta.units[s.shooter].side == side;
  return n;
}

// What the units of one type of one side did: their count, how many are
// alive at the end, their shots and the damage those dealt.
struct TypeTally {
  int units = 0, alive = 0, shots = 0;
  double damage_dealt = 0;
};

TypeTally type_tally(const Replay& r, int side, int type) {
  TypeTally t;
  const auto of_group = [&](int unit) {
    return unit >= 0 && unit < static_cast<int>(r.meta.units.size()) &&
           r.meta.units[unit].side == side && r.meta.units[unit].type == type;
  };
  const replay::Frame* last = r.frames.empty() ? nullptr : &r.frames.back();
  for (int i = 0; i < static_cast<int>(r.meta.units.size()); ++i) {
    if (!of_group(i)) continue;
    ++t.units;
    if (last && i < static_cast<int>(last->alive.size()) && last->alive[i]) ++t.alive;
  }
  for (const auto& s : r.shots) {
    if (!of_group(s.shooter)) continue;
    ++t.shots;
    t.damage_dealt += s.damage;
  }
  return t;
}

nlohmann::json behaviour_json(const replay::SideBehaviour& b) {
  return {{"label", b.label},
          {"labels", b.labels},
          {"units", b.units},
          {"unit_ticks", b.unit_ticks},
          {"shots", b.shots},
          {"fire_rate", b.fire_rate},
          {"contact_share", b.contact_share},
          {"outranging_share", b.outranging_share},
          {"shots_moving_away", b.shots_moving_away},
          {"shots_moving_across", b.shots_moving_across},
          {"nearest_over_own_range", b.nearest_over_own_range},
          {"nearest_over_enemy_range", b.nearest_over_enemy_range},
          {"retreat_share", b.retreat_share},
          {"surround_samples", b.surround_samples},
          {"surround", b.surround},
          {"surround_3d", b.surround_3d},
          {"spread_start", b.spread_start},
          {"spread_ratio", b.spread_ratio},
          {"spread", b.spread},
          {"altitude_spread", b.altitude_spread},
          {"turn_samples", b.turn_samples},
          {"turn_rate", b.turn_rate},
          {"tight_turn_share", b.tight_turn_share},
          {"climb_reversals_per_minute", b.climb_reversals}};
}

void print_info_json(const std::string& file, std::uint64_t bytes, const Replay& r,
                     const replay::Behaviour& behaviour) {
  const auto& m = r.meta;
  const std::uint64_t unit_ticks = static_cast<std::uint64_t>(r.frames.size()) * m.units.size();
  nlohmann::json j;
  j["file"] = file;
  j["bytes"] = bytes;
  j["bytes_per_unit_tick"] = unit_ticks ? static_cast<double>(bytes) / unit_ticks : 0.0;
  j["program"] = m.program;
  j["scenario"] = m.scenario;
  j["seed"] = m.seed;
  j["dt"] = m.dt;
  j["tick_limit"] = m.tick_limit;
  j["frames"] = r.frames.size();
  j["seconds"] = r.summary.ticks * m.dt;
  j["world"] = {{"min", m.world_min}, {"max", m.world_max}};
  for (const auto& t : m.types)
    j["unit_types"].push_back({{"name", t.name},
                               {"hp", t.max_hp},
                               {"max_speed", t.max_speed},
                               {"weapon_range", t.weapon_range},
                               {"weapon_cooldown", t.weapon_cooldown},
                               {"damage_per_attack", t.damage_per_attack}});
  for (int side = 0; side < replay::kSides; ++side) {
    int units = 0;
    for (const auto& u : m.units) units += u.side == side;
    j["sides"].push_back({{"name", m.sides[side].name},
                          {"units", units},
                          {"composition", replay::side_composition(m, side)},
                          {"controller", m.sides[side].controller},
                          {"controller_label", replay::controller_label(m, side)},
                          {"alive", r.summary.alive[side]},
                          {"damage_dealt", r.summary.damage_dealt[side]},
                          {"total_hp", r.summary.total_hp[side]},
                          {"shots", side_shots(r, side)},
                          {"behaviour", behaviour_json(behaviour.sides[side])}});
    // A side of several types also lists each type; one-type sides are as
    // they always were.
    if (behaviour.types[side].size() < 2) continue;
    for (const auto& tb : behaviour.types[side]) {
      const TypeTally t = type_tally(r, side, tb.type);
      j["sides"][side]["types"].push_back({{"name", m.types[tb.type].name},
                                           {"units", t.units},
                                           {"alive", t.alive},
                                           {"damage_dealt", t.damage_dealt},
                                           {"shots", t.shots},
                                           {"behaviour", behaviour_json(tb.behaviour)}});
    }
  }
  if (m.member.present)
    j["member"] = {{"run", m.member.run},
                   {"role", m.member.role},
                   {"id", m.member.id},
                   {"damage_done", m.member.damage_done},
                   {"survival", m.member.survival},
                   {"front_index", m.member.front_index},
                   {"front_size", m.member.front_size},
                   {"side", m.sides[m.member.side].name}};
  j["outcome"] = {{"ticks", r.summary.ticks},
                  {"winner", r.summary.winner < 0 ? nlohmann::json(nullptr)
                                                  : nlohmann::json(m.sides[r.summary.winner].name)},
                  {"damage_done", r.summary.damage_done},
                  {"survival", r.summary.survival}};
  std::printf("%s\n", j.dump().c_str());
}

// The two lines of a side's (or a type's) behaviour, indented by `indent`.
void print_behaviour_text(const replay::SideBehaviour& b, int indent) {
  std::string labels;
  for (const auto& l : b.labels) labels += (labels.empty() ? "" : "+") + l;
  std::printf(
      "%*sbehaviour %s: fire rate %.2f, contact %.2f, outranging %.2f, shots moving away "
      "%.2f\n",
      indent, "", labels.empty() ? "none" : labels.c_str(), b.fire_rate, b.contact_share,
      b.outranging_share, b.shots_moving_away);
  std::printf(
      "%*snearest enemy %.2f x own range (%.2f x its range), retreating %.2f, surround %.2f "
      "(3D %.2f, %d samples), spread x%.2f\n",
      indent, "", b.nearest_over_own_range, b.nearest_over_enemy_range, b.retreat_share, b.surround,
      b.surround_3d, b.surround_samples, b.spread_ratio);
  std::printf(
      "%*sturning %.3f rad/s, tight turns %.2f (%d samples), climb reversals %.1f a minute, "
      "spread %.0f (altitude %.0f)\n",
      indent, "", b.turn_rate, b.tight_turn_share, b.turn_samples, b.climb_reversals, b.spread,
      b.altitude_spread);
}

void print_info_text(const std::string& file, std::uint64_t bytes, const Replay& r,
                     const replay::Behaviour& behaviour) {
  const auto& m = r.meta;
  const std::uint64_t unit_ticks = static_cast<std::uint64_t>(r.frames.size()) * m.units.size();
  std::printf("%s: %s replay, %llu bytes (%.2f bytes per unit-tick)\n", file.c_str(),
              m.program.c_str(), static_cast<unsigned long long>(bytes),
              unit_ticks ? static_cast<double>(bytes) / unit_ticks : 0.0);
  std::printf("  scenario  %s, seed %llu: %d ticks (%.1f s, tick limit %d)\n", m.scenario.c_str(),
              static_cast<unsigned long long>(m.seed), r.summary.ticks, r.summary.ticks * m.dt,
              m.tick_limit);
  std::printf("  world     [%g, %g, %g] to [%g, %g, %g]\n", m.world_min[0], m.world_min[1],
              m.world_min[2], m.world_max[0], m.world_max[1], m.world_max[2]);
  if (m.member.present)
    std::printf(
        "  member    %llu (%s, %d of %d on the front of %s, driving the %s): damage done %.4f, "
        "survival %.4f\n",
        static_cast<unsigned long long>(m.member.id), m.member.role.c_str(),
        m.member.front_index + 1, m.member.front_size, m.member.run.c_str(),
        m.sides[m.member.side].name.c_str(), m.member.damage_done, m.member.survival);
  for (int side = 0; side < replay::kSides; ++side) {
    std::printf("  %-9s %s, controller %s (%s): alive %d, damage dealt %.1f, %d shots\n",
                m.sides[side].name.c_str(), replay::side_composition(m, side).c_str(),
                m.sides[side].controller.c_str(), replay::controller_label(m, side).c_str(),
                r.summary.alive[side], r.summary.damage_dealt[side], side_shots(r, side));
    print_behaviour_text(behaviour.sides[side], 12);
    // A side of several types: each type's own count, outcome and behaviour.
    if (behaviour.types[side].size() < 2) continue;
    for (const auto& tb : behaviour.types[side]) {
      const TypeTally t = type_tally(r, side, tb.type);
      std::printf("            %d %s: alive %d, damage dealt %.1f, %d shots\n", t.units,
                  m.types[tb.type].name.c_str(), t.alive, t.damage_dealt, t.shots);
      print_behaviour_text(tb.behaviour, 14);
    }
  }
  const int w = r.summary.winner;
  std::printf("  outcome   %s; damage done %.4f, survival %.4f\n",
              w < 0 ? "no winner" : (m.sides[w].name + " wins").c_str(), r.summary.damage_done,
              r.summary.survival);
}

void run_info(const ReplayOptions& opt) {
  const Replay r = replay::load_replay(opt.file);
  const std::uint64_t bytes = std::filesystem::file_size(opt.file);
  const replay::Behaviour behaviour = replay::analyse_behaviour(r);
  if (opt.json)
    print_info_json(opt.file, bytes, r, behaviour);
  else
    print_info_text(opt.file, bytes, r, behaviour);
}

int run_verify(const ReplayOptions& opt) {
  const VerifyResult v = verify_replay(opt.file);
  if (v.matches) {
    std::printf("%s: matches the simulation at every one of its %d frames\n", opt.file.c_str(),
                v.frames_checked);
    return kExitOk;
  }
  std::fprintf(stderr, "micro3d: %s: differs from the simulation: %s\n", opt.file.c_str(),
               v.difference.c_str());
  return kExitFailure;
}

// One row per unit and tick, streamed chunk by chunk so that memory stays
// flat however long the replay.
void run_export(const ReplayOptions& opt) {
  replay::ReplayReader reader(opt.file);
  const auto& m = reader.metadata();
  OutputFile out(opt.out);
  if (opt.csv)
    out.write("tick,time,unit,type,side,x,y,z,vx,vy,vz,hp,cooldown,alive\n");
  else
    out.write("[");
  std::vector<replay::Frame> frames;
  std::vector<replay::Shot> shots;
  std::vector<replay::Death> deaths;
  bool first = true;
  std::string row;
  for (int c = 0; c < reader.chunk_count(); ++c) {
    shots.clear();
    deaths.clear();
    reader.read_chunk(c, frames, shots, deaths);
    for (const replay::Frame& f : frames) {
      char time[32];
      std::snprintf(time, sizeof time, "%.10g", f.tick * m.dt);
      for (int i = 0; i < f.unit_count(); ++i) {
        const std::string& type = m.types[m.units[i].type].name;
        const std::string& side = m.sides[m.units[i].side].name;
        const double values[] = {f.px[i], f.py[i], f.pz[i], f.vx[i],
                                 f.vy[i], f.vz[i], f.hp[i], f.cooldown[i]};
        if (opt.csv) {
          row = std::to_string(f.tick) + "," + time + "," + std::to_string(i) + "," + type + "," +
                side;
          for (double v : values) row.append(",").append(exact_decimal(v));
          row.append(f.alive[i] ? ",1\n" : ",0\n");
        } else {
          static const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "hp", "cooldown"};
          row = std::string(first ? "\n" : ",\n") + "{\"tick\":" + std::to_string(f.tick) +
                ",\"time\":" + time + ",\"unit\":" + std::to_string(i) +
                ",\"type\":" + nlohmann::json(type).dump() +
                ",\"side\":" + nlohmann::json(side).dump();
          for (int k = 0; k < 8; ++k)
            row += ",\"" + std::string(names[k]) + "\":" + exact_decimal(values[k]);
          row += std::string(",\"alive\":") + (f.alive[i] ? "1" : "0") + "}";
        }
        out.write(row);
        first = false;
      }
    }
  }
  if (!opt.csv) out.write("\n]\n");
  out.commit();
}

// A directory's replays (its *.m3r, in name order), or the file itself.
std::vector<std::string> replay_files(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file or directory");
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(path))
    if (e.is_regular_file() && e.path().extension() == ".m3r") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(path + ": no .m3r replays in the directory");
  return files;
}

nlohmann::json summary_json(const replay::SideSummary& s) {
  nlohmann::json j = {{"name", s.name},
                      {"composition", s.composition},
                      {"replays", s.replays},
                      {"labels", s.labels}};
  for (const replay::SummaryMetric& m : replay::kSummaryMetrics)
    j[std::string("median_") + m.name] = s.*m.median;
  return j;
}

// Every path's summary, read in full before anything is printed, so bad
// input prints one line and nothing else.
void run_summary(const ReplayOptions& opt) {
  std::vector<std::array<replay::SideSummary, replay::kSides>> all;
  for (const std::string& p : opt.paths)
    all.push_back(replay::summarise_replay_files(replay_files(p)));
  if (opt.json) {
    nlohmann::json j = nlohmann::json::array();
    for (std::size_t k = 0; k < all.size(); ++k)
      j.push_back(
          {{"path", opt.paths[k]}, {"sides", {summary_json(all[k][0]), summary_json(all[k][1])}}});
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  for (std::size_t k = 0; k < all.size(); ++k) {
    std::printf("%s: %d replays\n", opt.paths[k].c_str(), all[k][0].replays);
    for (const replay::SideSummary& s : all[k])
      std::printf(
          "  %-9s %s: %s; medians: turning %.3f rad/s, tight turns %.2f, climb reversals %.1f "
          "a minute, spread %.0f (altitude %.0f)\n",
          s.name.c_str(), s.composition.c_str(), replay::label_counts(s).c_str(), s.turn_rate,
          s.tight_turn_share, s.climb_reversals, s.spread, s.altitude_spread);
  }
}

}  // namespace

void register_replay_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("replay", "Read replay files (.m3r)");
  cmd->require_subcommand(1);

  auto info_opt = std::make_shared<ReplayOptions>();
  CLI::App* info =
      cmd->add_subcommand("info", "Metadata, length, outcome and behaviour metrics of a replay");
  info->add_option("FILE", info_opt->file, "Replay file")->required();
  info->add_flag("--json", info_opt->json, "Print one JSON object");
  info->callback([info_opt] { run_info(*info_opt); });

  auto summary_opt = std::make_shared<ReplayOptions>();
  CLI::App* summary = cmd->add_subcommand(
      "summary",
      "Each side's behaviour over sets of replays: the labels' counts and the medians of the "
      "turn rate, tight-turn share, climb reversals a minute, spread and altitude spread "
      "(docs/BEHAVIOUR.md), one block per directory or file");
  summary->add_option("PATH", summary_opt->paths, "Directories of .m3r replays, or replay files")
      ->required();
  summary->add_flag("--json", summary_opt->json, "Print one JSON array, an object per PATH");
  summary->callback([summary_opt] { run_summary(*summary_opt); });

  auto verify_opt = std::make_shared<ReplayOptions>();
  CLI::App* verify = cmd->add_subcommand(
      "verify",
      "Simulate the replay's skirmish again from the inputs it carries and check that every "
      "tick matches; exit 0 only if it does (1 if it differs, 2 if the file is damaged)");
  verify->add_option("FILE", verify_opt->file, "Replay file")->required();
  verify->callback([verify_opt] {
    const int code = run_verify(*verify_opt);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });

  auto export_opt = std::make_shared<ReplayOptions>();
  CLI::App* exp = cmd->add_subcommand(
      "export",
      "One row per unit and tick: tick, time, unit, type, side, x, y, z, vx, vy, vz, hp, "
      "cooldown, alive");
  exp->add_option("FILE", export_opt->file, "Replay file")->required();
  auto* csv = exp->add_flag("--csv", export_opt->csv, "CSV with a header line");
  auto* json = exp->add_flag("--json", export_opt->json, "A JSON array of row objects");
  csv->excludes(json);
  exp->add_option("-o,--out", export_opt->out, "Output file (default: standard output)");
  exp->callback([export_opt] {
    if (!export_opt->csv && !export_opt->json)
      throw CLI::ValidationError("export", "choose --csv or --json");
    run_export(*export_opt);
  });
}

}  // namespace micro3d
