# FastEcslent's own unit numbers (includes/ent.h; its 3D vulture is the
# Banshee class), not Table I's. Speeds: ent.h's maxSpeed is knots(6.67) and
# knots(4.0) (utils.h: 0.514444444 units/s a knot), and physics3D1.cpp caps
# the speed at 3 maxSpeed (speed_regain 3 in world.yaml): 10.294 and 6.173.
# Accelerations feetPerSecondSquared(10) and (100) (0.3048 each), turn
# degreesPerSecond(5.5) (a Slerp rate), climbrate 2. Weapons: damage
# damage x damageFactor + damageBonus per attack (20 x 1 + 2, 8 x 1 + 1), one
# hit per attack, armor taken off by the target (unitWeapons.cpp takeDamage),
# cooldown and range as ent.h. Not modelled: per-type altitude limits (the
# Banshee's maxAltitude is 0, so its deltaAltitude is 0 and micro.cpp's
# clamp(desired, 2, 0) aims it at the ground) and the zealot's 60 shields
# (ent.h folds them into nothing: maxHitpoints 100).
units:
  FVulture:
    hp: 80
    max_speed: 10.294034     # 3 knots(6.67)
    acceleration: 3.048      # feetPerSecondSquared(10)
    turn_rate: 5.5           # degrees per second, Slerp
    climb_rate: 2
    damage: 22               # 20 x 1 + 2
    hits: 1
    range: 160
    cooldown: 2.1
    armor: 0
  FZealot:
    hp: 100
    max_speed: 6.1733336     # 3 knots(4.0)
    acceleration: 30.48      # feetPerSecondSquared(100)
    turn_rate: 5.5
    climb_rate: 2
    damage: 9                # 8 x 1 + 1
    hits: 1
    range: 15
    cooldown: 1.46667
    armor: 1
