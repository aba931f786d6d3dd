# Table I's numbers and the weapon reaches of configs/units.yaml; the laws'
# own constants from FastEcslent's ent.h where the paper is silent:
# maxRotationalSpeed 5.5 degrees/s (a Slerp rate here, world.yaml's
# turn_law) and climbrate 2 per second (the paper's r_c = 2). Acceleration
# as configs/units.yaml (FastEcslent's own are in its own speed units; with
# speed_regain 3 they matter only for the ticks after a shot).
units:
  FVulture:
    hp: 80
    max_speed: 64
    acceleration: 64
    turn_rate: 5.5       # degrees per second: Slerp fraction 0.0096 per tick
    climb_rate: 2        # units per second
    damage: 20
    hits: 1
    range: 160
    cooldown: 1.1
    armor: 0             # Table I has none
  FZealot:
    hp: 160
    max_speed: 40
    acceleration: 40
    turn_rate: 5.5
    climb_rate: 2
    damage: 16
    hits: 2
    range: 15
    cooldown: 1.24
    armor: 0
