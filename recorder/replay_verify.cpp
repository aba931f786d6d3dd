#include "recorder/replay_verify.hpp"

#include <cstdio>
#include <vector>

#include "recorder/skirmish_inputs.hpp"
#include "recorder/state_frame.hpp"
#include "replays/quantisation.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d {
namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The first way `file` differs from `sim` (both on the file's grid), or "".
// Units dead before this tick are not stored, so only their flag is compared.
std::string compare(const replay::Frame& file, const replay::Frame& sim,
                    const std::vector<std::uint8_t>& alive_before) {
  const std::string at = "tick " + std::to_string(sim.tick);
  struct Channel {
    const char* name;
    const std::vector<double>* file;
    const std::vector<double>* sim;
  };
  const Channel channels[] = {{"x", &file.px, &sim.px},
                              {"y", &file.py, &sim.py},
                              {"z", &file.pz, &sim.pz},
                              {"vx", &file.vx, &sim.vx},
                              {"vy", &file.vy, &sim.vy},
                              {"vz", &file.vz, &sim.vz},
                              {"hx", &file.hx, &sim.hx},
                              {"hy", &file.hy, &sim.hy},
                              {"hz", &file.hz, &sim.hz},
                              {"hp", &file.hp, &sim.hp},
                              {"cooldown", &file.cooldown, &sim.cooldown}};
  for (int i = 0; i < sim.unit_count(); ++i) {
    const std::string unit = at + ", unit " + std::to_string(i) + ": ";
    if (file.alive[i] != sim.alive[i])
      return unit + "alive " + std::to_string(file.alive[i]) + " in the file, " +
             std::to_string(sim.alive[i]) + " simulated";
    if (!alive_before[i]) continue;
    for (const Channel& c : channels)
      if ((*c.file)[i] != (*c.sim)[i])
        return unit + c.name + " " + number((*c.file)[i]) + " in the file, " + number((*c.sim)[i]) +
               " simulated";
  }
  for (int side = 0; side < replay::kSides; ++side) {
    if (file.im_cell[side] != sim.im_cell[side] || file.im_target[side] != sim.im_target[side])
      return at + ": side " + std::to_string(side) + "'s influence-map target differs (cell " +
             std::to_string(file.im_cell[side]) + " in the file, " +
             std::to_string(sim.im_cell[side]) + " simulated)";
  }
  return "";
}

std::string compare_events(int tick, const std::vector<replay::Shot>& file_shots,
                           std::size_t& shot_at, const std::vector<replay::Shot>& sim_shots,
                           const std::vector<replay::Death>& file_deaths, std::size_t& death_at,
                           const std::vector<replay::Death>& sim_deaths, int hp_bits) {
  const std::string at = "tick " + std::to_string(tick) + ": ";
  for (const replay::Shot& s : sim_shots) {
    if (shot_at >= file_shots.size() || file_shots[shot_at].tick != tick)
      return at + "the file lacks the shot of unit " + std::to_string(s.shooter);
    const replay::Shot& f = file_shots[shot_at++];
    const double damage = replay::dequantise(replay::quantise(s.damage, hp_bits), hp_bits);
    if (f.shooter != s.shooter || f.target != s.target || f.damage != damage)
      return at + "shot " + std::to_string(f.shooter) + " -> " + std::to_string(f.target) + " (" +
             number(f.damage) + ") in the file, " + std::to_string(s.shooter) + " -> " +
             std::to_string(s.target) + " (" + number(damage) + ") simulated";
  }
  if (shot_at < file_shots.size() && file_shots[shot_at].tick == tick)
    return at + "the file has a shot the simulation does not (unit " +
           std::to_string(file_shots[shot_at].shooter) + ")";
  for (const replay::Death& d : sim_deaths) {
    if (death_at >= file_deaths.size() || file_deaths[death_at].tick != tick ||
        file_deaths[death_at].unit != d.unit)
      return at + "the file lacks the death of unit " + std::to_string(d.unit);
    ++death_at;
  }
  if (death_at < file_deaths.size() && file_deaths[death_at].tick == tick)
    return at + "the file has a death the simulation does not (unit " +
           std::to_string(file_deaths[death_at].unit) + ")";
  return "";
}

// Steps the skirmish and compares as it goes, stopping at the first difference.
class Comparer : public SkirmishObserver {
 public:
  Comparer(const replay::Replay& replay, const replay::Quantisation& q) : file_(replay), q_(q) {}

  void on_start(const SkirmishModel& model, const SkirmishState& state) override {
    if (state.unit_count != static_cast<int>(file_.meta.units.size())) {
      difference_ = "the simulation places " + std::to_string(state.unit_count) +
                    " units, the file holds " + std::to_string(file_.meta.units.size());
      return;
    }
    frame_.resize(state.unit_count);
    alive_before_.assign(state.unit_count, 1);
    check(model, state);
  }
  void on_tick(const SkirmishModel& model, const SkirmishState& state) override {
    check(model, state);
  }
  void on_end(const SkirmishModel&, const SkirmishState&, const Outcome& outcome) override {
    if (!difference_.empty()) return;
    const replay::Summary& s = file_.summary;
    const replay::Summary o = summary_of(outcome);
    if (s.ticks != o.ticks || s.alive != o.alive || s.damage_dealt != o.damage_dealt ||
        s.total_hp != o.total_hp || s.winner != o.winner || s.damage_done != o.damage_done ||
        s.survival != o.survival)
      difference_ = "the outcome differs: the file says " + std::to_string(s.ticks) +
                    " ticks, damage done " + number(s.damage_done) + ", survival " +
                    number(s.survival) + "; the simulation " + std::to_string(o.ticks) +
                    " ticks, " + number(o.damage_done) + ", " + number(o.survival);
  }

  const std::string& difference() const { return difference_; }
  int checked() const { return checked_; }

 private:
  void check(const SkirmishModel& model, const SkirmishState& state) {
    if (!difference_.empty()) return;
    if (state.tick >= static_cast<int>(file_.frames.size())) {
      difference_ = "the simulation runs past the file's last tick " +
                    std::to_string(file_.frames.size() - 1);
      return;
    }
    fill_frame(model, state, frame_);
    replay::snap_to_grid(frame_, q_);
    difference_ = compare(file_.frames[state.tick], frame_, alive_before_);
    if (difference_.empty() && state.tick > 0) {
      fill_events(state, shots_, deaths_);
      difference_ = compare_events(state.tick, file_.shots, shot_at_, shots_, file_.deaths,
                                   death_at_, deaths_, q_.hp_bits);
    }
    alive_before_ = frame_.alive;
    ++checked_;
  }

  const replay::Replay& file_;
  replay::Quantisation q_;
  replay::Frame frame_;
  std::vector<std::uint8_t> alive_before_;
  std::vector<replay::Shot> shots_;
  std::vector<replay::Death> deaths_;
  std::size_t shot_at_ = 0, death_at_ = 0;
  std::string difference_;
  int checked_ = 0;
};

}  // namespace

VerifyResult verify_replay(const std::string& path) {
  replay::Quantisation q;
  const replay::Replay file = replay::load_replay(path, &q);
  const PreparedSkirmish p = prepare(setup_of(file.meta, path), path);
  Comparer comparer(file, q);
  run_skirmish(p.model, p.scenario, p.seed, &comparer);
  VerifyResult r;
  r.frames_checked = comparer.checked();
  r.difference = comparer.difference();
  if (r.difference.empty() && comparer.checked() != static_cast<int>(file.frames.size()))
    r.difference = "the file holds " + std::to_string(file.frames.size()) +
                   " frames, the simulation ends after " + std::to_string(comparer.checked());
  r.matches = r.difference.empty();
  return r;
}

}  // namespace micro3d
