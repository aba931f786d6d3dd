# The baseline AI: "hand tuned potential field parameters that essentially
# caused fzealots to move towards and attack the closest enemy unit". Each
# unit's target field pulls it, with constant strength, toward its nearest
# living enemy; a weak short-range repulsion between friends keeps the group
# from collapsing onto one point. Every other field is off.
target: nearest-enemy
fields:
  friend_distance_attract: {c: 0, e: 0}
  friend_distance_repel: {c: 50, e: -7}
  enemy_distance_attract: {c: 0, e: 0}
  enemy_distance_repel: {c: 0, e: 0}
  friend_health_attract: {c: 0, e: 0}
  friend_health_repel: {c: 0, e: 0}
  enemy_health_attract: {c: 0, e: 0}
  enemy_health_repel: {c: 0, e: 0}
  friend_cooldown_attract: {c: 0, e: 0}
  friend_cooldown_repel: {c: 0, e: 0}
  enemy_cooldown_attract: {c: 0, e: 0}
  enemy_cooldown_repel: {c: 0, e: 0}
  target: {c: 1000, e: 0}
influence_map: {radius: 0, falloff: 0, w_health: 0, w_cooldown: 0, w_const: 0}
