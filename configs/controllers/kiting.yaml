# A hand-written kiting controller for vultures (tests/skirmish_test.cpp uses
# it to show that the model lets kiting exist). Each unit's target field pulls
# it toward its nearest enemy, harder the farther it is (e = 8), while every
# enemy repels it, harder the nearer it is (e = -7); the two balance inside
# the vulture's reach (160) and well outside the melee zealot's (15). Friends
# repel each other so the three vultures spread and are not caught together.
# (Tuned by hand: with target c = 5000 the vultures mostly hang back out of
# range; with 10000 they destroy 90% of the zealots but all die.)
target: nearest-enemy
fields:
  friend_distance_attract: {c: 0, e: 0}
  friend_distance_repel: {c: 3000, e: -7}
  enemy_distance_attract: {c: 0, e: 0}
  enemy_distance_repel: {c: 10000, e: -7}
  friend_health_attract: {c: 0, e: 0}
  friend_health_repel: {c: 0, e: 0}
  enemy_health_attract: {c: 0, e: 0}
  enemy_health_repel: {c: 0, e: 0}
  friend_cooldown_attract: {c: 0, e: 0}
  friend_cooldown_repel: {c: 0, e: 0}
  enemy_cooldown_attract: {c: 0, e: 0}
  enemy_cooldown_repel: {c: 0, e: 0}
  target: {c: 7000, e: 8}
influence_map: {radius: 0, falloff: 0, w_health: 0, w_cooldown: 0, w_const: 0}
