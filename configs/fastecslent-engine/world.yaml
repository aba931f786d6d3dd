# The FastEcslent engine profile: configs/fastecslent/'s mechanics (the
# public dr-rahul-dubey/FastEcslent) with the engine's own numbers too: its
# unit definitions (units.yaml) and gameMgr.cpp's scenarios (scenarios.yaml).
# `--config-dir configs/fastecslent-engine` selects it (docs/MODEL.md,
# "Profiles").
world:
  # FastEcslent's map corner (-5000, -5000) stands at (0, 0) here (its
  # scenarios are centred on (5000, 5000)), and the box is a whole number of
  # its 78.125-unit cells from it on every side (528 x 528 x 13 cells), so
  # the influence-map grid is its grid. Units fly at most 10.3 units/s: no
  # wall is ever met.
  min: [-15625, -15625, 0]
  max: [25625, 25625, 1000]
  dt: 0.1
  # FastEcslent runs up to options' maxFrames (100000 frames, 10 000 s at
  # 0.1 s a frame); we keep the paper profiles' 300 s: thirty times cheaper
  # per skirmish, and most skirmishes end (or stall) well before.
  tick_limit: 3000
influence_map:
  cell_size: 78.125         # main.cpp: mapSize 10000 over imapx 128 cells
  rebuild_interval: 200     # InfluenceMap.cpp: the lowest cell is refreshed every 20 s
  ownership: own-map        # InfluenceMap.cpp updateEntNeighborhood, GameMgr::tick
  first_rebuild: after-interval  # InfluenceMap.cpp: enemyMin starts at cell (0, 0, 0), first refreshed after 20 s
  # FastEcslent's cell (0, 0, 0): its centre is 39 units in from the map's
  # corner (-5000, 0, -5000), the map centred on the scenarios' (0, 0): here
  # the scenarios' centre is (5000, 5000), so the corner is (0, 0, 0).
  initial_target: [39.0625, 39.0625, 39.0625]
  tie_break: entity-order   # InfluenceMap.cpp setMinMax: the first strictly lower cell
weapons:
  cooldown_clock: engaged   # unitWeapons.cpp: the timer runs only in dealDamageToTarget
  start: loaded             # unitWeapons.cpp: cooldownTimer = weaponInfo.cooldown
  on_fire: stop             # unitWeapons.cpp: speed = 0.1 after a shot
  targeting: closest-ever   # distanceMgr.cpp: closestEnemyDistance is never reset
  cooldown_reset: restart   # unitWeapons.cpp: cooldownTimer = weaponInfo.cooldown after a shot
motion:
  speed_law: top-speed      # micro.cpp Micro::init (desired = max, every tick); physics3D1.cpp
  speed_regain: 3           # physics3D1.cpp: speed = clamp(3 speed, min, 3 max)
  turn_law: slerp           # physics3D1.cpp: Slerp(maxRotationalSpeed dt, rot, desired)
  vertical_law: altitude-target  # micro.cpp desiredAltitude; physics3D1.cpp climbrate dt
  altitude_gain: 10         # ent.h deltaAltitude = (maxAltitude - minAltitude) / 100
  altitude_aim_floor: 2     # micro.cpp: clamp(desiredAltitude, 2, maxAltitude)
  altitude_clamp: none      # physics3D1.cpp: the altitude clamp's result is discarded
  arrival: coast            # micro.cpp Micro::done(): heading and altitude held near the target
  arrival_radius: 141.42135623730951  # squared distance <= 2 turningRadius^2, turningRadius 100 (ent.h)
fields:
  target_law: fastecslent   # micro.cpp: c / (d + 1)^e along pos - target
  # gene (the sign of c_13 decides: a negative one repels, as micro.cpp
  # applies it) | attract (always toward the target, strength |c_13|: the
  # paper's "a single attractive potential field exerted by the target
  # location"). Influence-map targets only, like target_law.
  target_sign: gene
chromosome:
  decoder: fastecslent      # gameMgr.cpp extractParametersFromChromosome
