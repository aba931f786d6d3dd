// micro3d.Skirmish: the simulator one tick at a time, the player side's
// desired directions and speeds given from Python.
//
// Design note: the skirmish is the simulator's own (sim/skirmish), set up as
// `micro3d simulate` sets it up (skirmish_controllers, setup_from_config,
// prepare, place_units). An action replaces, for one tick, the desired
// direction the potential fields gave each player unit and, with a fourth
// column, the desired speed the movement law would derive from it, through
// sim::SteeringOverride, after the fields and before weapons and movement;
// everything else (the opponent's controller, weapons, the movement law) is
// the simulator's. Stepping without actions is Skirmish::step() itself, so
// a skirmish stepped to its end is the skirmish `simulate` runs, and
// stepping with the directions the fields chose (field_directions), and
// the law's speeds for them (field_speeds), changes nothing, bit for bit:
// what the tests check.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>

#include "base/input_error.hpp"
#include "python/py_common.hpp"
#include "python/py_outcome.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "sim/skirmish.hpp"

namespace micro3d::python {
namespace {

// The player's units' directions (and speeds) for one tick: the fields'
// choice and the law's speed for it are kept (field_directions,
// field_speeds) and, when actions are given, replaced by them.
class PlayerSteering : public SteeringOverride {
 public:
  void steer(const SkirmishState& state, std::span<double> fx, std::span<double> fy,
             std::span<double> fz, std::span<double> desired_speed) override {
    const int begin = state.side_begin[kPlayer], end = state.side_end[kPlayer];
    fields.resize(3 * (end - begin));
    speeds.resize(end - begin);
    for (int i = begin; i < end; ++i) {
      const int k = i - begin;
      fields[3 * k] = fx[i], fields[3 * k + 1] = fy[i], fields[3 * k + 2] = fz[i];
      speeds[k] = skirmish->law_desired_speed(i, fx[i], fy[i], fz[i]);
      if (!actions) continue;
      const double* a = actions + columns * k;
      fx[i] = a[0], fy[i] = a[1], fz[i] = a[2];
      if (columns == 4) desired_speed[i] = a[3];
    }
  }

  const Skirmish* skirmish = nullptr;
  const double* actions = nullptr;  // [player units, columns], or null: the fields' own
  int columns = 3;                  // 3: directions; 4: directions and desired speeds
  std::vector<double> fields;       // [player units, 3], the last tick's
  std::vector<double> speeds;       // [player units], the law's for `fields`
};

class PySkirmish {
 public:
  PySkirmish(const std::string& scenario, std::uint64_t seed, const py::handle& config,
             const py::handle& chromosome, const py::handle& params, const py::handle& opponent,
             const py::handle& ticks)
      : sim_(config_of(config)) {
    const std::string bits =
        chromosome.is_none() ? std::string() : chromosome_text(chromosome, "chromosome");
    const std::string params_path = optional_path(params, "params");
    if (!bits.empty() && !params_path.empty()) throw InputError("--params excludes --chromosome");
    int tick_limit = 0;
    if (!ticks.is_none()) {
      tick_limit = ticks.cast<int>();
      if (tick_limit < 1 || tick_limit > 100000000)
        throw InputError("ticks: " + std::to_string(tick_limit) +
                         " is not a tick limit from 1 to 100000000");
    }
    const ScenarioSpec& sc = find_scenario(*sim_, scenario);
    setup_ = setup_from_config(
        *sim_, scenario, seed, tick_limit,
        skirmish_controllers(*sim_, sc, bits, params_path, optional_path(opponent, "opponent")));
    prepared_ = std::make_unique<PreparedSkirmish>(prepare(setup_, sim_->dir));
    start(seed);
  }

  py::dict reset(const py::handle& seed) {
    start(seed.is_none() ? prepared_->seed : seed.cast<std::uint64_t>());
    return observe();
  }

  py::dict observe() const {
    const SkirmishState& s = skirmish_->state();
    const py::ssize_t n = s.unit_count;
    auto vectors = [&](const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z) {
      std::vector<double> v(3 * n);
      for (py::ssize_t i = 0; i < n; ++i) v[3 * i] = x[i], v[3 * i + 1] = y[i], v[3 * i + 2] = z[i];
      return to_numpy(std::move(v), {n, 3});
    };
    py::dict d;
    d["tick"] = s.tick;
    d["positions"] = vectors(s.px, s.py, s.pz);
    d["velocities"] = vectors(s.vx, s.vy, s.vz);
    d["headings"] = vectors(s.hx, s.hy, s.hz);
    d["speed"] = to_numpy(std::vector<double>(s.speed), {n});
    d["hp"] = to_numpy(std::vector<double>(s.hp), {n});
    d["cooldown"] = to_numpy(std::vector<double>(s.cooldown), {n});
    d["alive"] = to_numpy(std::vector<std::uint8_t>(s.alive), {n}).attr("view")("bool");
    std::vector<double> targets;
    for (const auto& t : s.im_target) targets.insert(targets.end(), {t.x(), t.y(), t.z()});
    d["im_target"] = to_numpy(std::move(targets), {2, 3});
    d["im_cell"] =
        to_numpy(std::vector<int>(s.im_target_cell.begin(), s.im_target_cell.end()), {2});
    return d;
  }

  py::dict step(const py::handle& actions) {
    const int players = player_units();
    py::array_t<double, py::array::c_style | py::array::forcecast> given;
    steering_.actions = nullptr;
    if (!actions.is_none()) {
      given = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(actions);
      if (!given || given.ndim() != 2 || given.shape(0) != players ||
          (given.shape(1) != 3 && given.shape(1) != 4))
        throw InputError("actions: expected an array of shape (" + std::to_string(players) +
                         ", 3) or (" + std::to_string(players) +
                         ", 4), one desired direction (and desired speed) per player unit");
      const int columns = static_cast<int>(given.shape(1));
      const double* a = given.data();
      for (py::ssize_t k = 0; k < given.size(); ++k)
        if (!std::isfinite(a[k]))
          throw InputError("actions: row " + std::to_string(k / columns) + " is not finite");
      steering_.actions = a;
      steering_.columns = columns;
    }
    skirmish_->step(&steering_);
    steering_.actions = nullptr;
    return observe();
  }

  int player_units() const {
    const SkirmishState& s = skirmish_->state();
    return s.side_end[kPlayer] - s.side_begin[kPlayer];
  }
  bool done() const { return skirmish_->finished(); }
  bool terminated() const {
    const SkirmishState& s = skirmish_->state();
    return s.alive_count[kPlayer] == 0 || s.alive_count[kOpponent] == 0;
  }
  bool truncated() const { return done() && !terminated(); }
  py::object field_directions() const {
    if (steering_.fields.empty()) return py::none();
    return to_numpy(std::vector<double>(steering_.fields), {player_units(), 3});
  }
  py::object field_speeds() const {
    if (steering_.speeds.empty()) return py::none();
    return to_numpy(std::vector<double>(steering_.speeds), {player_units()});
  }
  py::object outcome() const {
    return make_outcome(skirmish_->outcome(), prepared_->model.world.dt, nullptr, nullptr);
  }
  py::array_t<int> unit_side() const {
    return to_numpy(std::vector<int>(skirmish_->state().side), {skirmish_->state().unit_count});
  }
  py::array_t<int> unit_type() const {
    return to_numpy(std::vector<int>(skirmish_->state().type), {skirmish_->state().unit_count});
  }
  double dt() const { return prepared_->model.world.dt; }
  std::uint64_t seed() const { return seed_; }

 private:
  void start(std::uint64_t seed) {
    seed_ = seed;
    const std::vector<UnitPlacement> units = place_units(prepared_->scenario, seed);
    skirmish_ = std::make_unique<Skirmish>(prepared_->model, units);
    steering_.skirmish = skirmish_.get();
    steering_.fields.clear();
    steering_.speeds.clear();
  }

  std::shared_ptr<const SimConfig> sim_;
  SkirmishSetup setup_;
  std::unique_ptr<PreparedSkirmish> prepared_;  // the model the skirmish points to
  std::unique_ptr<Skirmish> skirmish_;
  PlayerSteering steering_;
  std::uint64_t seed_ = 0;
};

}  // namespace

void add_skirmish(py::module_& m) {
  py::class_<PySkirmish>(m, "Skirmish",
                         "The simulator one tick at a time; the player side's desired directions "
                         "and speeds may be given each tick, the opponent keeps its controller.")
      .def(py::init<const std::string&, std::uint64_t, const py::handle&, const py::handle&,
                    const py::handle&, const py::handle&, const py::handle&>(),
           py::arg("scenario"), py::arg("seed") = 1, py::kw_only(), py::arg("config") = py::none(),
           py::arg("chromosome") = py::none(), py::arg("params") = py::none(),
           py::arg("opponent") = py::none(), py::arg("ticks") = py::none(),
           "Set up as micro3d.simulate does (the same arguments); the player's controller steers "
           "whenever step() is given no actions.")
      .def("reset", &PySkirmish::reset, py::arg("seed") = py::none(),
           "Place the units again (with `seed`, else the last one) at tick 0; returns observe()")
      .def("observe", &PySkirmish::observe,
           "The state: tick, positions, velocities, headings ([units, 3]), speed, hp, cooldown "
           "(seconds until the weapon is ready; <= 0 ready), alive ([units]), im_target [2, 3] "
           "and im_cell [2] (each side's influence-map target). Units: player first.")
      .def("step", &PySkirmish::step, py::arg("actions") = py::none(),
           "One tick. actions: None (the player's controller), [player units, 3] desired "
           "directions replacing the potential fields' for this tick (the movement law turns "
           "toward a direction and sets the speed from the angle; a zero vector stops), or "
           "[player units, 4]: directions and desired speeds (units/s, clamped to [0, "
           "max_speed]) replacing the law's. Returns observe(); a finished skirmish does not "
           "change.")
      .def_property_readonly("field_directions", &PySkirmish::field_directions,
                             "[player units, 3]: the directions the potential fields chose in "
                             "the last step (before actions replaced them); None before one")
      .def_property_readonly("field_speeds", &PySkirmish::field_speeds,
                             "[player units]: the desired speeds the movement law derived from "
                             "field_directions in the last step; None before one")
      .def_property_readonly("done", &PySkirmish::done, "A side is wiped out or the limit reached")
      .def_property_readonly("terminated", &PySkirmish::terminated, "A side is wiped out")
      .def_property_readonly("truncated", &PySkirmish::truncated,
                             "The tick limit ended it with both sides alive")
      .def_property_readonly("player_units", &PySkirmish::player_units,
                             "Units of the player side (the first rows)")
      .def_property_readonly("unit_side", &PySkirmish::unit_side, "[units] 0 player, 1 opponent")
      .def_property_readonly("unit_type", &PySkirmish::unit_type,
                             "[units] index into Config.unit_types")
      .def_property_readonly("dt", &PySkirmish::dt, "Seconds per tick")
      .def_property_readonly("seed", &PySkirmish::seed, "The placement's seed")
      .def("outcome", &PySkirmish::outcome, "The outcome so far (micro3d.Outcome)");
}

}  // namespace micro3d::python
