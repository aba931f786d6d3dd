#include "python/py_outcome.hpp"

#include <pybind11/stl.h>

#include <string>

#include "recorder/state_frame.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d::python {
namespace {

constexpr const char* kSideNames[kSideCount] = {"player", "opponent"};

// One side's part of an outcome, as `micro3d simulate --json` gives it.
struct SideOutcome {
  int units = 0, alive = 0, kills = 0;
  double damage_dealt = 0, total_hp = 0;
};

struct OutcomeView {
  int ticks = 0;
  double seconds = 0;
  int winner = -1;
  double damage_done = 0, survival = 0;
  std::array<SideOutcome, kSideCount> sides;
  // None unless recorded (simulate(record=...)) or read (read_replay).
  py::object metadata = py::none();
  py::object positions = py::none(), velocities = py::none(), headings = py::none();
  py::object hp = py::none(), cooldown = py::none(), alive = py::none();
  py::object im_cell = py::none(), im_target = py::none();
  py::object shots = py::none(), deaths = py::none(), hits = py::none();
  py::object unit_side = py::none(), unit_type = py::none();
};

template <class T>
py::array_t<T> events_array(const std::vector<T>& events) {
  py::array_t<T> a(static_cast<py::ssize_t>(events.size()));
  if (!events.empty()) std::copy(events.begin(), events.end(), a.mutable_data());
  return a;
}

void move_trajectory(Trajectory& t, const replay::Metadata* meta, OutcomeView& v) {
  const py::ssize_t f = t.frames, n = t.units;
  v.positions = to_numpy(std::move(t.positions), {f, n, 3});
  v.velocities = to_numpy(std::move(t.velocities), {f, n, 3});
  v.headings = to_numpy(std::move(t.headings), {f, n, 3});
  v.hp = to_numpy(std::move(t.hp), {f, n});
  v.cooldown = to_numpy(std::move(t.cooldown), {f, n});
  v.alive = to_numpy(std::move(t.alive), {f, n}).attr("view")("bool");
  v.im_cell = to_numpy(std::move(t.im_cell), {f, 2});
  v.im_target = to_numpy(std::move(t.im_target), {f, 2, 3});
  // The model has no misses: an attack's hits land together, and a shot
  // with damage 0 is one wasted on a unit already dead.
  std::vector<replay::Shot> hits;
  for (const replay::Shot& s : t.shots)
    if (s.damage > 0) hits.push_back(s);
  v.shots = events_array(t.shots);
  v.hits = events_array(hits);
  v.deaths = events_array(t.deaths);
  if (meta) {
    std::vector<int> side, type;
    for (const replay::UnitInfo& u : meta->units) side.push_back(u.side), type.push_back(u.type);
    v.unit_side = to_numpy(std::move(side), {n});
    v.unit_type = to_numpy(std::move(type), {n});
  }
}

}  // namespace

void Trajectory::add_frame(const replay::Frame& f) {
  if (frames == 0) units = f.unit_count();
  for (int i = 0; i < units; ++i) {
    positions.insert(positions.end(), {f.px[i], f.py[i], f.pz[i]});
    velocities.insert(velocities.end(), {f.vx[i], f.vy[i], f.vz[i]});
    headings.insert(headings.end(), {f.hx[i], f.hy[i], f.hz[i]});
  }
  hp.insert(hp.end(), f.hp.begin(), f.hp.end());
  cooldown.insert(cooldown.end(), f.cooldown.begin(), f.cooldown.end());
  alive.insert(alive.end(), f.alive.begin(), f.alive.end());
  for (int side = 0; side < kSideCount; ++side) {
    im_cell.push_back(f.im_cell[side]);
    im_target.insert(im_target.end(), f.im_target[side].begin(), f.im_target[side].end());
  }
  ++frames;
}

TrajectoryObserver::TrajectoryObserver(replay::Metadata m, SkirmishObserver* next)
    : meta(std::move(m)), next_(next) {}

void TrajectoryObserver::on_start(const SkirmishModel& model, const SkirmishState& state) {
  describe_units(model, state, meta);
  frame_.resize(state.unit_count);
  fill_frame(model, state, frame_);
  trajectory.add_frame(frame_);
  if (next_) next_->on_start(model, state);
}

void TrajectoryObserver::on_tick(const SkirmishModel& model, const SkirmishState& state) {
  fill_frame(model, state, frame_);
  trajectory.add_frame(frame_);
  fill_events(state, shots_, deaths_);
  // A replay's events carry the frame they lead to (1 = the first step,
  // replays/replay.hpp), as read_replay gives them; the simulator's carry
  // the ticks completed before the step.
  for (replay::Shot& e : shots_) e.tick = state.tick;
  for (replay::Death& e : deaths_) e.tick = state.tick;
  trajectory.shots.insert(trajectory.shots.end(), shots_.begin(), shots_.end());
  trajectory.deaths.insert(trajectory.deaths.end(), deaths_.begin(), deaths_.end());
  if (next_) next_->on_tick(model, state);
}

void TrajectoryObserver::on_end(const SkirmishModel& model, const SkirmishState& state,
                                const Outcome& outcome) {
  if (next_) next_->on_end(model, state, outcome);
}

py::dict metadata_dict(const replay::Metadata& meta) {
  py::dict d;
  d["program"] = meta.program;
  d["scenario"] = meta.scenario;
  d["seed"] = meta.seed;
  d["dt"] = meta.dt;
  d["tick_limit"] = meta.tick_limit;
  d["world_min"] = py::make_tuple(meta.world_min[0], meta.world_min[1], meta.world_min[2]);
  d["world_max"] = py::make_tuple(meta.world_max[0], meta.world_max[1], meta.world_max[2]);
  py::list types;
  for (const replay::UnitTypeInfo& t : meta.types) {
    py::dict td;
    td["name"] = t.name;
    td["max_hp"] = t.max_hp;
    td["max_speed"] = t.max_speed;
    td["weapon_range"] = t.weapon_range;
    td["weapon_cooldown"] = t.weapon_cooldown;
    td["damage_per_attack"] = t.damage_per_attack;
    types.append(td);
  }
  d["types"] = types;
  py::list sides;
  for (const replay::SideInfo& s : meta.sides) {
    py::dict sd;
    sd["name"] = s.name;
    sd["controller"] = s.controller;
    sd["controller_text"] = s.controller_text;
    sd["label"] = s.label;
    sides.append(sd);
  }
  d["sides"] = sides;
  if (meta.member.present) {
    py::dict md;
    md["run"] = meta.member.run;
    md["role"] = meta.member.role;
    md["id"] = meta.member.id;
    md["damage_done"] = meta.member.damage_done;
    md["survival"] = meta.member.survival;
    md["front_index"] = meta.member.front_index;
    md["front_size"] = meta.member.front_size;
    md["side"] = meta.member.side;
    d["member"] = md;
  } else {
    d["member"] = py::none();
  }
  py::dict inputs;
  for (const auto& [name, text] : meta.inputs) inputs[py::str(name)] = text;
  d["inputs"] = inputs;
  return d;
}

py::object make_outcome(const Outcome& o, double dt, Trajectory* trajectory,
                        const replay::Metadata* meta) {
  OutcomeView v;
  v.ticks = o.ticks;
  v.seconds = o.ticks * dt;
  v.winner = o.winner;
  v.damage_done = o.damage_done;
  v.survival = o.survival;
  for (int side = 0; side < kSideCount; ++side)
    v.sides[side] = {o.units[side], o.alive[side], o.units[1 - side] - o.alive[1 - side],
                     o.damage_dealt[side], o.total_hp[side]};
  if (meta) v.metadata = metadata_dict(*meta);
  if (trajectory) move_trajectory(*trajectory, meta, v);
  return py::cast(std::move(v));
}

void add_outcome(py::module_& m) {
  // The events' NumPy structured types, field for field the replay's.
  PYBIND11_NUMPY_DTYPE(replay::Shot, tick, shooter, target, damage);
  PYBIND11_NUMPY_DTYPE(replay::Death, tick, unit);
  py::class_<SideOutcome>(m, "SideOutcome", "One side's part of an outcome")
      .def_readonly("units", &SideOutcome::units, "Units at the start")
      .def_readonly("alive", &SideOutcome::alive, "Units alive at the end")
      .def_readonly("kills", &SideOutcome::kills, "Enemy units killed")
      .def_readonly("damage_dealt", &SideOutcome::damage_dealt, "Damage dealt to the other side")
      .def_readonly("total_hp", &SideOutcome::total_hp, "Hit points at the start")
      .def("__repr__", [](const SideOutcome& s) {
        return "SideOutcome(units=" + std::to_string(s.units) +
               ", alive=" + std::to_string(s.alive) + ", kills=" + std::to_string(s.kills) +
               ", damage_dealt=" + py::repr(py::float_(s.damage_dealt)).cast<std::string>() + ")";
      });

  py::class_<OutcomeView>(m, "Outcome",
                          "How a skirmish ended (as `micro3d simulate --json`), and when recorded "
                          "or read from a replay, every tick's state and the events")
      .def_readonly("ticks", &OutcomeView::ticks, "Ticks played")
      .def_readonly("seconds", &OutcomeView::seconds, "ticks x dt")
      .def_property_readonly(
          "winner",
          [](const OutcomeView& v) -> py::object {
            if (v.winner < 0) return py::none();
            return py::str(kSideNames[v.winner]);
          },
          "'player', 'opponent', or None (no side was wiped out)")
      .def_readonly("damage_done", &OutcomeView::damage_done,
                    "The player's damage dealt over the opponent's starting hp")
      .def_readonly("survival", &OutcomeView::survival,
                    "1 - the player's damage taken over its starting hp")
      .def_property_readonly(
          "player", [](const OutcomeView& v) { return v.sides[kPlayer]; }, "Side 0")
      .def_property_readonly(
          "opponent", [](const OutcomeView& v) { return v.sides[kOpponent]; }, "Side 1")
      .def_readonly("metadata", &OutcomeView::metadata,
                    "The replay's metadata as a dict (None unless recorded or read)")
      .def_readonly("positions", &OutcomeView::positions,
                    "[frames, units, 3] float64; frame t is the state after tick t (0: the start)")
      .def_readonly("velocities", &OutcomeView::velocities,
                    "[frames, units, 3] units per second over the last tick")
      .def_readonly("headings", &OutcomeView::headings, "[frames, units, 3] unit vectors")
      .def_readonly("hp", &OutcomeView::hp, "[frames, units] hit points")
      .def_readonly("cooldown", &OutcomeView::cooldown,
                    "[frames, units] share of the weapon's cooldown still to go, 0 (ready) to 1")
      .def_readonly("alive", &OutcomeView::alive, "[frames, units] bool")
      .def_readonly("im_cell", &OutcomeView::im_cell,
                    "[frames, 2] each side's influence-map target cell (-1: none)")
      .def_readonly("im_target", &OutcomeView::im_target, "[frames, 2, 3] the centre of that cell")
      .def_readonly("shots", &OutcomeView::shots,
                    "Structured array (tick, shooter, target, damage): every attack; damage is "
                    "what the target lost (0: wasted on a unit already dead)")
      .def_readonly("hits", &OutcomeView::hits,
                    "The shots that took hit points (damage > 0): an attack's hits land "
                    "together, there are no misses")
      .def_readonly("deaths", &OutcomeView::deaths,
                    "Structured array (tick, unit); an event's tick is the frame after it (the "
                    "unit is alive in frame tick - 1, dead in frame tick)")
      .def_readonly("unit_side", &OutcomeView::unit_side, "[units] 0 player, 1 opponent")
      .def_readonly("unit_type", &OutcomeView::unit_type, "[units] index into metadata['types']")
      .def("__repr__", [](const OutcomeView& v) {
        return "Outcome(ticks=" + std::to_string(v.ticks) + ", winner=" +
               (v.winner < 0 ? std::string("None") : std::string(kSideNames[v.winner])) +
               ", damage_done=" + py::repr(py::float_(v.damage_done)).cast<std::string>() +
               ", survival=" + py::repr(py::float_(v.survival)).cast<std::string>() + ")";
      });

  m.def(
      "read_replay",
      [](const py::handle& path) {
        const std::string file = path_of(path, "path");
        replay::Replay r;
        {
          py::gil_scoped_release free_python;
          r = replay::load_replay(file);
        }
        Trajectory t;
        for (const replay::Frame& f : r.frames) t.add_frame(f);
        t.shots = std::move(r.shots);
        t.deaths = std::move(r.deaths);
        return make_outcome(outcome_of(r.meta, r.summary), r.meta.dt, &t, &r.meta);
      },
      py::arg("path"),
      "Read a replay (.m3r) into an Outcome with its metadata and arrays (the file's "
      "quantised values: positions within 1/512 unit). A damaged or foreign file raises "
      "micro3d.ReplayError naming the byte offset, as `micro3d replay info` does.");
}

}  // namespace micro3d::python
