# FastEcslent's baseline, FixedMicro in gameMgr.cpp, in micro3d's c x^e
# (there c / x^e, so the exponents are negated here; x = 1 + d / 1000):
# friends attract 500 / x^2 and repel 10000 / x^2, enemies attract
# 8000 / x^0.5 and repel 800 / x^2, target 2500 / (d + 1) (world.yaml's
# target_law: fastecslent reads the target's (c, e) as FastEcslent does), and
# its influence-map parameters (radius 2, deltaFraction 0.5, w1 1, w2 1,
# w3 10). Its target is the lowest cell of the other side's map.
target: influence-map
fields:
  friend_distance_attract: {c: 500, e: -2}
  friend_distance_repel: {c: 10000, e: -2}
  enemy_distance_attract: {c: 8000, e: -0.5}
  enemy_distance_repel: {c: 800, e: -2}
  friend_health_attract: {c: 0, e: 0}
  friend_health_repel: {c: 0, e: 0}
  enemy_health_attract: {c: 0, e: 0}
  enemy_health_repel: {c: 0, e: 0}
  friend_cooldown_attract: {c: 0, e: 0}
  friend_cooldown_repel: {c: 0, e: 0}
  enemy_cooldown_attract: {c: 0, e: 0}
  enemy_cooldown_repel: {c: 0, e: 0}
  target: {c: 2500, e: 1}
influence_map: {radius: 2, falloff: 0.5, w_health: 1, w_cooldown: 1, w_const: 10}
