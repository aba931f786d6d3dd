#include "sim/weapons.hpp"

#include <algorithm>

namespace micro3d {

void fire_weapons(SkirmishState& s, const std::vector<WeaponSpec>& weapons,
                  const std::vector<int>& nearest, const std::vector<double>& nearest_d2, double dt,
                  const WeaponRules& rules) {
  const bool while_engaged = rules.cooldown_clock == WeaponRules::CooldownClock::kWhileEngaged;
  for (int i = 0; i < s.unit_count; ++i) {
    if (!s.alive[i]) continue;
    const WeaponSpec& w = weapons[i];
    const int target = nearest[i];
    const bool in_range = target >= 0 && nearest_d2[i] <= w.range2;
    // kReadyEpsilon, not 0: a cooldown left at +1e-16 by rounding would count
    // down once more while idle, and the carry below would shorten the next
    // period by a whole tick.
    if (s.cooldown[i] > kReadyEpsilon && (in_range || !while_engaged)) s.cooldown[i] -= dt;
    if (s.cooldown[i] > kReadyEpsilon || !in_range) continue;
    // Armour is taken off each hit (never below 0); overkill is wasted: each
    // hit takes at most what the target has left.
    const double per_hit = std::max(0.0, w.damage_per_hit - weapons[target].armor);
    double dealt = 0;
    for (int h = 0; h < w.hits; ++h) {
      const double hit = std::min(per_hit, s.hp[target]);
      s.hp[target] -= hit;
      dealt += hit;
    }
    s.damage_dealt[s.side[i]] += dealt;
    // Carry the part of a tick by which the weapon was late, so the mean
    // period is the cooldown itself and not a whole number of ticks; or
    // restart the full cooldown (a whole number of ticks, FastEcslent).
    s.cooldown[i] = rules.cooldown_reset == WeaponRules::CooldownReset::kRestart
                        ? w.cooldown
                        : std::max(s.cooldown[i], -dt) + w.cooldown;
    s.shots.push_back({s.tick, i, target, dealt});
    if (rules.stop_to_fire) s.speed[i] = 0;
  }
  for (int i = 0; i < s.unit_count; ++i) {
    if (s.alive[i] && s.hp[i] <= 0) {
      s.hp[i] = 0;
      s.alive[i] = 0;
      s.alive_count[s.side[i]] -= 1;
      s.deaths.push_back({s.tick, i});
    }
  }
}

}  // namespace micro3d
