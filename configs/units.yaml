# Unit types. hp, max_speed, damage x hits, range and cooldown are Table I of
# the paper; climb_rate is its r_c = 2 per tick at dt = 0.1 s. The paper leaves
# acceleration and turn rate open: a unit reaches top speed in one second and
# turns around (180 degrees) in one second (docs/MODEL.md).
units:
  FVulture:
    hp: 80
    max_speed: 64        # units per second
    acceleration: 64     # units per second^2
    turn_rate: 180       # degrees per second
    climb_rate: 20       # units per second
    damage: 20           # per hit
    hits: 1              # hits per attack
    range: 256
    cooldown: 1.1        # seconds
  FZealot:
    hp: 160
    max_speed: 40
    acceleration: 40
    turn_rate: 180
    climb_rate: 20
    damage: 16
    hits: 2
    range: 224
    cooldown: 1.24
