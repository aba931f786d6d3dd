# Unit types. hp, max_speed, damage x hits and cooldown are Table I of the
# paper. Its "Weapon's Range" (256, 224) are StarCraft's and FastEcslent's
# sight ranges; the weapons reach StarCraft's and FastEcslent's 160 (five
# tiles) and 15 (melee: "A Zealot is a melee unit with short attack range").
# Sight plays no part: "we disable fog of war" (docs/MODEL.md, "Units"). climb_rate is its r_c = 2, in units per second as FastEcslent's physics3D1 moves the altitude (climbrate x dtime). The paper leaves
# acceleration and turn rate open: a unit reaches top speed in one second and
# turns around (180 degrees) in one second (docs/MODEL.md). armor (optional,
# absent: 0) is taken off each hit a unit receives, never below 0.
units:
  FVulture:
    hp: 80
    max_speed: 64        # units per second
    acceleration: 64     # units per second^2
    turn_rate: 180       # degrees per second
    climb_rate: 2        # units per second (the paper's r_c)
    damage: 20           # per hit
    hits: 1              # hits per attack
    range: 160           # Table I's 256 is its sight
    cooldown: 1.1        # seconds
    armor: 0             # taken off each hit received; Table I has none (FastEcslent's ent.h: 0)
  FZealot:
    hp: 160
    max_speed: 40
    acceleration: 40
    turn_rate: 180
    climb_rate: 2
    damage: 16
    hits: 2
    range: 15            # melee; Table I's 224 is its sight
    cooldown: 1.24
    armor: 0             # Table I has none (FastEcslent's ent.h: 1)
