# The paper-words profile (docs/MODEL.md, "Profiles"; docs/RESULTS.md, issue
# 16): the shipped default until issue 16, the paper's words throughout with
# the altitude following a 3D heading (vertical speed bounded by a climb rate
# of 20 units/s). --config-dir configs/paper-words. The other files are
# configs/'s (links).
# The arena and the clock (docs/MODEL.md, "World").
world:
  # x, y, altitude. The paper bounds only the altitude (0 to 1000); x and y
  # reach farther than a unit can fly in the tick limit from any scenario's
  # units (within [3600, 6400]: 300 s at 64 units/s is 19 200), so no wall is
  # ever met, as in FastEcslent, which has none.
  min: [-16000, -16000, 0]
  max: [26000, 26000, 1000]
  dt: 0.1                   # seconds per tick (10 Hz)
  tick_limit: 3000          # 300 s, then the skirmish ends as it stands
influence_map:
  cell_size: 100            # world units per cell edge (420 x 420 x 10 cells)
  rebuild_interval: 10      # ticks between rebuilds (once a second)
  # Whose parameters weigh a side's map: enemy-map (each side maps its enemies
  # with its own parameters, the paper's words) | own-map (each unit adds to
  # its own side's map with its own side's parameters, and a side targets the
  # lowest cell of the other side's map: FastEcslent's InfluenceMap.cpp).
  ownership: enemy-map
  # start (a rebuild at tick 0, then every interval) | after-interval (the
  # first rebuild after one interval; until then every influence-map target
  # is initial_target: FastEcslent's lowest cell starts at its map's first
  # cell, InfluenceMap.cpp)
  first_rebuild: start
  initial_target: [39.0625, 39.0625, 39.0625]  # after-interval only: where FastEcslent's cell (0, 0, 0) stands
  # centroid (ties to the cell nearest the side's centroid, then the lowest
  # index) | entity-order (the first strictly lower cell of FastEcslent's
  # setMinMax scan: source by source, each cube by x, altitude, y)
  tie_break: centroid
weapons:
  cooldown_clock: engaged   # always (StarCraft) | engaged (counts only while the nearest enemy is in range)
  start: loaded             # ready (may fire at tick 0) | loaded (a full cooldown to wait first)
  on_fire: stop             # keep-moving | stop (the shooter's speed drops to 0)
  # nearest (the nearest living enemy now: "targets the nearest enemy unit") |
  # closest-ever (the closest enemy ever seen, dead or alive, until a living
  # one comes closer: FastEcslent's DistanceMgr never resets its record)
  targeting: nearest
  # carry (the remaining cooldown grows by the cooldown: the late part of a
  # tick carries over, a mean period of the cooldown itself) | restart (set
  # to the full cooldown: ceil(cooldown / dt) ticks, FastEcslent's unitWeapons.cpp)
  cooldown_reset: carry
# Steering laws (docs/MODEL.md, "Movement").
motion:
  # desired-speed (max_speed (1 + cos theta) / 2, the paper's words) |
  # top-speed (always the top speed: FastEcslent's Micro::init and physics3D1)
  speed_law: desired-speed
  speed_regain: 1           # top-speed: speed <- min(top, regain (speed stepped toward top / regain)); FastEcslent 3
  turn_law: rate            # rate (turn_rate bounds the turn per second) | slerp (turn_rate dt of the remaining angle per tick)
  # heading (altitude follows a 3D heading, vertical speed bounded by the
  # climb rate) | altitude-target (a horizontal heading; altitude moves at the
  # climb rate toward z + altitude_gain n F_z, n the living units)
  vertical_law: heading
  altitude_gain: 10         # altitude-target only; FastEcslent's deltaAltitude, (max - min altitude) / 100
  altitude_aim_floor: 0     # altitude-target only: its aim is at least this (FastEcslent's micro.cpp: 2)
  # box (the altitude is clamped to the world box after each move) | none
  # (not clamped: FastEcslent's physics3D1.cpp discards its clamp; x and y
  # stay clamped to the box)
  altitude_clamp: box
  # none | coast (within arrival_radius of an influence-map target the
  # desired heading and altitude are held: FastEcslent's Micro::done())
  arrival: none
  arrival_radius: 141.42135623730951  # coast only; FastEcslent's sqrt(2) x turningRadius 100
fields:
  # bounded: c (1 + d/1000)^e toward the target (the paper's "attractive"
  # field with the engine's bounded base) | fastecslent: c / (d + 1)^e from
  # the target toward the unit (micro.cpp). The law of influence-map targets
  # (FastEcslent's only kind); a nearest-enemy target (the paper's baseline)
  # is always bounded, attracting.
  target_law: bounded
  # gene (the sign of c_13 decides: a negative one repels, as micro.cpp
  # applies it) | attract (always toward the target, strength |c_13|: the
  # paper's "a single attractive potential field exerted by the target
  # location"). Influence-map targets only, like target_law.
  target_sign: gene
# How a chromosome's 226 bits are read (docs/MODEL.md, "Chromosome"):
# paper (most significant bit first, top code at the top of each range,
# integer exponents, influence-map bits 4+4+3+3+4) | fastecslent (gameMgr.cpp's
# extractParametersFromChromosome: least significant bit first, code k of n
# bits onto min + k (max - min) / 2^n, bits 3+3+4+4+4, fields c / x^e)
chromosome:
  decoder: paper
