# The FastEcslent profile: the authors' engine's mechanics (the public
# dr-rahul-dubey/FastEcslent, the paper's simulator) wherever its code decides
# one; the paper's numbers (Table I, the altitudes, the scenarios) otherwise.
# `--config-dir configs/fastecslent` selects it. Each law is documented with
# the file that shows it in docs/MODEL.md ("Profiles").
world:
  min: [-16000, -16000, 0]
  max: [26000, 26000, 1000]
  dt: 0.1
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
