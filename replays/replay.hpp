#pragma once
// A replay in memory: what a skirmish was (metadata), what happened tick by
// tick (frames), and its events. The file format (docs/REPLAY_FORMAT.md)
// stores exactly this, quantised; this header depends on the standard
// library only, so the renderer can read replays without the simulator.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d::replay {

inline constexpr int kSides = 2;  // 0: the player, 1: the opponent

// What a viewer needs to know about a unit type.
struct UnitTypeInfo {
  std::string name;
  double max_hp = 0;
  double max_speed = 0;
  double weapon_range = 0;
  double weapon_cooldown = 0;    // seconds between attacks
  double damage_per_attack = 0;  // damage per hit x hits per attack
};

struct UnitInfo {
  int type = 0;  // index into Metadata::types
  int side = 0;
};

struct SideInfo {
  std::string name;             // "player", "opponent"
  std::string controller;       // "chromosome", "params", "baseline"
  std::string controller_text;  // a parameter file's contents (YAML; a chromosome is one key)
  // The controller in words, for people (videos, cards): "evolved member 83
  // (knee)", "kiting.yaml". Empty: say what `controller` is (version 1
  // files have none).
  std::string label;
};

// Where a replay's controller came from when it is a member of a run's front.
struct MemberInfo {
  bool present = false;
  std::string run;   // the run directory as given
  std::string role;  // e.g. "most-damage-done", "knee", "most-survival", "member"
  std::uint64_t id = 0;
  double damage_done = 0;  // the member's objectives over the run's training scenarios
  double survival = 0;
  int front_index = 0;  // position in the front sorted by damage done, ascending
  int front_size = 0;
  // The side the member's chromosome drives (1 in a zealot run). Version 1
  // files do not say: the reader takes the one chromosome side, else 0.
  int side = 0;
};

struct Metadata {
  std::string program;  // e.g. "micro3d 0.1.0"
  std::string scenario;
  std::uint64_t seed = 0;  // of the unit placement
  double dt = 0;           // seconds per tick
  int tick_limit = 0;
  std::array<double, 3> world_min{}, world_max{};
  std::vector<UnitTypeInfo> types;
  std::vector<UnitInfo> units;  // side 0 first, then side 1
  std::array<SideInfo, kSides> sides;
  MemberInfo member;
  // Named texts from which the skirmish can be simulated again (for
  // `replay verify`); opaque to this library. Names are unique.
  std::vector<std::pair<std::string, std::string>> inputs;
};

// The state after one tick (tick 0: the start), structure-of-arrays over the
// units. Heading is a unit vector; cooldown is the remaining fraction of the
// weapon's cooldown in [0, 1] (0: ready).
struct Frame {
  int tick = 0;
  std::vector<double> px, py, pz;
  std::vector<double> vx, vy, vz;  // units per second over the last tick
  std::vector<double> hx, hy, hz;
  std::vector<double> hp;
  std::vector<double> cooldown;
  std::vector<std::uint8_t> alive;
  // Each side's influence-map target: the cell index (-1: none) and its centre.
  std::array<int, kSides> im_cell{-1, -1};
  std::array<std::array<double, 3>, kSides> im_target{};

  void resize(int units);
  int unit_count() const { return static_cast<int>(px.size()); }
};

struct Shot {
  int tick = 0;  // the tick in which the attack happened (1 = the first step)
  int shooter = 0;
  int target = 0;
  double damage = 0;
};

struct Death {
  int tick = 0;
  int unit = 0;
};

// How the skirmish ended, from side 0's point of view like the simulator's outcome.
struct Summary {
  int ticks = 0;  // steps taken; frames hold ticks + 1 states
  std::array<int, kSides> alive{};
  std::array<double, kSides> damage_dealt{}, total_hp{};
  int winner = -1;  // -1: none
  double damage_done = 0;
  double survival = 0;
};

struct Replay {
  Metadata meta;
  std::vector<Frame> frames;  // frames[t].tick == t
  std::vector<Shot> shots;    // in tick order
  std::vector<Death> deaths;  // in tick order
  Summary summary;
};

// A side's composition, "3 FVulture + 10 FZealot": each unit type the side
// has, in the metadata's type order, with its count (`replay info`, the
// renderer's reel captions).
std::string side_composition(const Metadata& meta, int side);

// The same in the plural, as videos name a side: "3 FVultures + 1 FZealot".
std::string side_units(const Metadata& meta, int side);

// A side's controller in words: its label, or else what its kind says
// ("baseline AI", "parameter file", "evolved chromosome").
std::string controller_label(const Metadata& meta, int side);

// The sides in a word, for the banner ("FZealots win"): each side's unit
// type in the plural when each side has one type and the two differ, else
// the sides' own names ("player", "opponent").
std::array<std::string, kSides> short_side_names(const Metadata& meta);

// "3 FVultures: evolved member 83 (knee)", how videos and cards name a side.
std::string side_description(const Metadata& meta, int side);

}  // namespace micro3d::replay
