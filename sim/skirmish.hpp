#pragma once
// One skirmish: a model, the per-tick state, and the stages of a tick
// (influence maps, potential fields, weapons, movement) in that order.
#include <array>
#include <span>
#include <vector>

#include "sim/control_groups.hpp"
#include "sim/influence_map.hpp"
#include "sim/movement.hpp"
#include "sim/potential_fields.hpp"
#include "sim/skirmish_model.hpp"
#include "sim/skirmish_state.hpp"
#include "sim/weapons.hpp"

namespace micro3d {

struct Outcome {
  int ticks = 0;
  std::array<int, kSideCount> units{}, alive{};
  std::array<double, kSideCount> damage_dealt{}, total_hp{};
  int winner = -1;         // the side with units left when the other has none; -1: none
  double damage_done = 0;  // side 0's damage dealt / side 1's total hp
  double survival = 0;     // 1 - side 0's damage taken / side 0's total hp
};

// The two objectives from one side's point of view: damage dealt over the
// other side's starting hp, and 1 - damage taken over its own starting hp.
struct SideObjectives {
  double damage_done = 0;
  double survival = 0;
};
SideObjectives objectives_of(const Outcome& outcome, int side);

// Sees the skirmish after its start and after every tick (the recorder of
// replays is one). state.shots and state.deaths hold that tick's events.
class SkirmishObserver {
 public:
  virtual ~SkirmishObserver() = default;
  virtual void on_start(const SkirmishModel&, const SkirmishState&) {}
  virtual void on_tick(const SkirmishModel&, const SkirmishState&) {}
  virtual void on_end(const SkirmishModel&, const SkirmishState&, const Outcome&) {}
};

// Overrides units' desired directions and speeds for one tick
// (Skirmish::step's argument), for controllers that live outside the
// simulator (the Python module's step API, python/). steer() is called after
// the potential fields have set every unit's desired direction for this tick
// and before the weapons fire and the units move; fx, fy, fz hold those
// directions (one entry per unit, indexed as the state's arrays) and it may
// overwrite any of them. Movement reads a direction as the fields' own: its
// heading is the direction, the desired speed follows from the angle to the
// current heading (sim/movement.hpp), and a zero vector keeps the heading
// and asks for speed 0. desired_speed comes filled with kLawSpeed (NaN: the
// law's own); a value written there replaces the law's desired speed for
// that unit and tick, clamped to [0, max_speed] (sim/movement.hpp,
// kLawSpeed). Without an override, step() costs one null test more.
class SteeringOverride {
 public:
  virtual ~SteeringOverride() = default;
  virtual void steer(const SkirmishState& state, std::span<double> fx, std::span<double> fy,
                     std::span<double> fz, std::span<double> desired_speed) = 0;
};

class Skirmish {
 public:
  // `model` must outlive the skirmish. Throws InputError for a placement of an
  // unknown unit type or side, or units not ordered side 0 then side 1.
  Skirmish(const SkirmishModel& model, std::span<const UnitPlacement> units);

  // One tick; `steering` (may be null) overrides desired directions and
  // speeds in it.
  void step(SteeringOverride* steering = nullptr);
  // The desired speed the movement law derives for unit i from direction
  // (fx, fy, fz) in the state as it is (law_desired_speed, sim/movement.hpp):
  // what a SteeringOverride gives back to change nothing.
  double law_desired_speed(int i, double fx, double fy, double fz) const;
  bool finished() const;
  // Steps until finished, telling `observer` (may be null) about each tick.
  // Without an observer it stops early once no weapon can fire again before
  // the tick limit (out_of_reach_until_limit): the remaining ticks could not
  // change a hit point, so the outcome is theirs (ticks at the limit), bit
  // for bit; state() then stays at the tick where it stopped.
  Outcome run(SkirmishObserver* observer = nullptr);
  // Whether every pair of enemies is too far apart to come within weapon
  // range before the tick limit, at the fastest either could close, and no
  // weapon holds a target in range (closest-ever records): from here on no
  // shot can be fired.
  bool out_of_reach_until_limit() const;

  const SkirmishState& state() const { return state_; }
  Outcome outcome() const;

 private:
  void update_influence_targets();
  void gather_blocks();
  void compute_fields();
  // world.motion.arrival coast: group g's units near its target keep their
  // heading and altitude (fx_, fy_, fz_ replaced).
  void coast_near_target(const ControlGroup& g);
  void move_units(const double* desired_speed);
  int side_group_count(int side) const;
  const ControllerParams* enemy_params(int side) const;
  void merge_nearest(const FieldBlock& own, const FieldBlock& other);

  const SkirmishModel& model_;
  SkirmishState state_;
  bool settled_ = false;  // run() stopped early: nothing can change before the limit
  InfluenceMap influence_map_;

  // Per-unit constants, copied out of the unit types once.
  std::vector<MotionLimits> motion_;
  MotionTable motion_table_;
  std::vector<WeaponSpec> weapons_;
  std::vector<double> max_hp_;

  // Scratch reused every tick (no allocation once constructed).
  std::vector<ControlGroup> groups_;
  std::vector<std::vector<double>> felt_;  // [viewer * groups + other]: felt_terms

  std::vector<InfluenceSource> sources_;
  std::vector<double> fx_, fy_, fz_;
  std::vector<double> desired_speed_;  // a SteeringOverride's, kLawSpeed: none
  std::vector<int> nearest_;
  std::vector<double> nearest_d2_;
};

// Convenience: place the scenario's units and run to the end.
Outcome run_skirmish(const SkirmishModel& model, const ScenarioSpec& scenario, std::uint64_t seed,
                     SkirmishObserver* observer = nullptr);

}  // namespace micro3d
