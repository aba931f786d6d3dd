#pragma once
// What steers one side: the paper's 13 potential fields, its influence-map
// function and the rule that picks the point the target field pulls toward.
#include <array>
#include <string_view>
#include <vector>

namespace micro3d {

// The paper's order: c1/e1 .. c13/e13 (odd: attraction, even: repulsion).
enum Field : int {
  kFriendDistanceAttract,  // c1
  kFriendDistanceRepel,    // c2
  kEnemyDistanceAttract,   // c3
  kEnemyDistanceRepel,     // c4
  kFriendHealthAttract,    // c5
  kFriendHealthRepel,      // c6
  kEnemyHealthAttract,     // c7
  kEnemyHealthRepel,       // c8
  kFriendCooldownAttract,  // c9
  kFriendCooldownRepel,    // c10
  kEnemyCooldownAttract,   // c11
  kEnemyCooldownRepel,     // c12
  kTarget,                 // c13
  kFieldCount
};

// The names used in parameter files and reports, in Field order.
inline constexpr std::array<std::string_view, kFieldCount> kFieldNames = {"friend_distance_attract",
                                                                          "friend_distance_repel",
                                                                          "enemy_distance_attract",
                                                                          "enemy_distance_repel",
                                                                          "friend_health_attract",
                                                                          "friend_health_repel",
                                                                          "enemy_health_attract",
                                                                          "enemy_health_repel",
                                                                          "friend_cooldown_attract",
                                                                          "friend_cooldown_repel",
                                                                          "enemy_cooldown_attract",
                                                                          "enemy_cooldown_repel",
                                                                          "target"};

// One field of the form c x^e. Chromosomes give integer exponents (the
// paper's -7..8); parameter files may give any exponent in that range
// (FastEcslent's baseline uses 1/x^0.5), which costs a std::pow per use.
struct FieldParam {
  double c = 0;
  double e = 0;
};

inline constexpr int kMinExponent = -7;
inline constexpr int kMaxExponent = 8;
inline constexpr double kMaxCoefficient = 10000;

// I_s = w_health R_h + w_cooldown R_c + w_const; I_d = I_s falloff; a cell at
// Chebyshev distance d <= radius (cells) receives I_s - d I_d.
struct InfluenceMapParams {
  int radius = 0;         // r, cells, 0..8
  double falloff = 0;     // I_f, 0..1
  double w_health = 0;    // w1, 0..1
  double w_cooldown = 0;  // w2, 0..1
  double w_const = 0;     // w3, 0..8
};

enum class TargetRule {
  kInfluenceMap,  // the side's lowest-valued influence-map cell (evolved sides)
  kNearestEnemy,  // each unit's nearest living enemy (the baseline AI)
};

struct ControllerParams {
  std::array<FieldParam, kFieldCount> fields{};
  InfluenceMapParams im{};
  TargetRule target = TargetRule::kInfluenceMap;
};

std::string_view target_rule_name(TargetRule rule);

// A side's controller: one parameter block per unit type it commands
// (docs/MODEL.md, "Mixed sides"). A unit follows the block of its type; a
// block for kEveryType serves each type that has no block of its own. The
// paper's one-type sides have a single block.
inline constexpr int kEveryType = -1;

struct TypeBlock {
  int unit_type = kEveryType;  // index into the unit catalog, or kEveryType
  ControllerParams params{};
};

struct SideController {
  std::vector<TypeBlock> blocks;

  SideController() = default;
  // One block for every unit type: what a parameter file or a 226-bit
  // chromosome gives on its own.
  SideController(const ControllerParams& every_type)  // NOLINT: implicit by design
      : blocks{{kEveryType, every_type}} {}

  // Index in `blocks` of the block that steers units of `unit_type`, or -1.
  int block_index(int unit_type) const;
};

}  // namespace micro3d
