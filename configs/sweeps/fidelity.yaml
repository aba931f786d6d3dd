# The fidelity sweep (issue 16, docs/SWEEP.md, docs/RESULTS.md): every
# reading of the paper that the authors' engine (FastEcslent) decides
# otherwise, and the opponent chain, as two-level factors. The first level of
# each factor is configs/ as shipped (the paper's words, with FastEcslent's
# vertical physics since issue 16); the second is the other reading
# (docs/MODEL.md names the FastEcslent file of each). 16 factors in 32 cells: a two-level fractional factorial of resolution IV (main effects
# are not aliased with two-factor interactions; two-factor interactions are
# aliased in chains with one another, listed in effects.csv).
#
#   micro3d sweep --design configs/sweeps/fidelity.yaml --out runs/fidelity
#
# Not a factor: FastEcslent's horizon (engine.cpp: maxFrames 100000, 10 000 s
# against 300 s): a cell would take about 30 times as long (docs/SWEEP.md).
sweep:
  description: the paper's readings against FastEcslent's, and the opponent chain
  experiment: paper
  scale: screen          # configs/experiments/paper.yaml: 2 seeds, 300 random chromosomes, 50 random scenarios
factors:
  chain:
    description: the opponent chain (baseline, or the paper's manual co-evolution)
    levels:
      baseline:
      paper:
        experiments/paper.yaml: {paper.scales.screen.chain: paper}
  speed:
    description: always the top speed, regained x3 a tick after a stop (micro.cpp, physics3D1.cpp)
    levels:
      desired-speed:
      top-speed:
        world.yaml: {motion.speed_law: top-speed, motion.speed_regain: 3}
  turn:
    description: Slerp turn of 5.5 degrees/s of the remaining angle (physics3D1.cpp, ent.h)
    levels:
      rate:
      slerp:
        world.yaml: {motion.turn_law: slerp}
        units.yaml: {units.FVulture.turn_rate: 5.5, units.FZealot.turn_rate: 5.5}
  vertical:
    description: horizontal heading, altitude aimed at z + 10 n F_z (at least 2), climb 2 units/s, no altitude clamp (micro.cpp, physics3D1.cpp; the shipped default since issue 16), against the paper-words profile's 3D heading with a climb of 20 units/s
    levels:
      altitude-target:
      heading:
        world.yaml: {motion.vertical_law: heading, motion.altitude_aim_floor: 0, motion.altitude_clamp: box}
        units.yaml: {units.FVulture.climb_rate: 20, units.FZealot.climb_rate: 20}
  targeting:
    description: weapons fire at the closest enemy ever recorded (distanceMgr.cpp)
    levels:
      nearest:
      closest-ever:
        world.yaml: {weapons.targeting: closest-ever}
  target_law:
    description: the target field c / (d + 1)^e, away from the target for c > 0 (micro.cpp)
    levels:
      bounded:
      fastecslent:
        world.yaml: {fields.target_law: fastecslent}
  influence_map:
    description: each side's own map with its own parameters, cells of 78.125, refreshed every 20 s, first after 20 s from cell (0, 0, 0), first strictly lower cell (InfluenceMap.cpp, main.cpp)
    levels:
      paper:
      engine:
        world.yaml:
          influence_map.ownership: own-map
          influence_map.cell_size: 78.125
          influence_map.rebuild_interval: 200
          influence_map.first_rebuild: after-interval
          influence_map.tie_break: entity-order
  baseline:
    description: FastEcslent's FixedMicro as the baseline zealots (gameMgr.cpp)
    levels:
      nearest-enemy:
      fixedmicro:
        baseline.yaml:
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
  clouds:
    description: clouds centred on the ground below their centre (gameMgr.cpp Spread ignores its centre)
    levels:
      group:
      ground:
        scenarios.yaml:
          scenarios.zealot-cloud.groups.1.centring: ground
          scenarios.vulture-cloud.groups.0.centring: ground
  speeds:
    description: the engine's motion scale, 3 knots(6.67) and 3 knots(4.0) units/s, accelerations 10 and 100 ft/s^2 (ent.h, physics3D1.cpp)
    levels:
      table-1:
      engine:
        units.yaml:
          units.FVulture.max_speed: 10.294034
          units.FVulture.acceleration: 3.048
          units.FZealot.max_speed: 6.1733336
          units.FZealot.acceleration: 30.48
  stats:
    description: the engine's unit numbers, hp 80 and 100, damage 20 + 2 and 8 + 1 a hit, cooldown 2.1 and 1.46667 s, zealot armour 1 (ent.h, unitWeapons.cpp)
    levels:
      table-1:
      engine:
        units.yaml:
          units.FVulture.damage: 22
          units.FVulture.cooldown: 2.1
          units.FZealot.hp: 100
          units.FZealot.damage: 9
          units.FZealot.hits: 1
          units.FZealot.cooldown: 1.46667
          units.FZealot.armor: 1
  geometry:
    description: the engine's scenarios, 25 zealots, cubes of half-side 100 at altitude 400 (500 apart), shells of radius 491 to 510 with lattice directions (gameMgr.cpp)
    levels:
      paper:
      engine:
        scenarios.yaml:
          scenarios.clump-vs-clump.groups.0.shape: cube
          scenarios.clump-vs-clump.groups.0.center: [5250, 5000, 400]
          scenarios.clump-vs-clump.groups.0.half_side: 100
          scenarios.clump-vs-clump.groups.0.radius: null
          scenarios.clump-vs-clump.groups.1.count: 25
          scenarios.clump-vs-clump.groups.1.shape: cube
          scenarios.clump-vs-clump.groups.1.center: [4750, 5000, 400]
          scenarios.clump-vs-clump.groups.1.half_side: 100
          scenarios.clump-vs-clump.groups.1.radius: null
          scenarios.zealot-cloud.groups.0.shape: cube
          scenarios.zealot-cloud.groups.0.center: [5000, 5000, 400]
          scenarios.zealot-cloud.groups.0.half_side: 100
          scenarios.zealot-cloud.groups.0.radius: null
          scenarios.zealot-cloud.groups.1.count: 25
          scenarios.zealot-cloud.groups.1.shape: spread
          scenarios.zealot-cloud.groups.1.center: [5000, 5000, 400]
          scenarios.zealot-cloud.groups.1.radius: 500
          scenarios.zealot-cloud.groups.1.thickness: 10
          scenarios.vulture-cloud.groups.0.shape: spread
          scenarios.vulture-cloud.groups.0.center: [5000, 5000, 400]
          scenarios.vulture-cloud.groups.0.radius: 500
          scenarios.vulture-cloud.groups.0.thickness: 10
          scenarios.vulture-cloud.groups.1.count: 25
          scenarios.vulture-cloud.groups.1.shape: cube
          scenarios.vulture-cloud.groups.1.center: [5000, 5000, 400]
          scenarios.vulture-cloud.groups.1.half_side: 100
          scenarios.vulture-cloud.groups.1.radius: null
          scenarios.random.groups.1.count: 25
  heading:
    description: every unit starts heading +x (ent.cpp never sets the rotation from the random yaw)
    levels:
      random:
      plus-x:
        scenarios.yaml:
          scenarios.clump-vs-clump.groups.0.heading: [1, 0, 0]
          scenarios.clump-vs-clump.groups.1.heading: [1, 0, 0]
          scenarios.zealot-cloud.groups.0.heading: [1, 0, 0]
          scenarios.zealot-cloud.groups.1.heading: [1, 0, 0]
          scenarios.vulture-cloud.groups.0.heading: [1, 0, 0]
          scenarios.vulture-cloud.groups.1.heading: [1, 0, 0]
          scenarios.random.groups.0.heading: [1, 0, 0]
          scenarios.random.groups.1.heading: [1, 0, 0]
  cooldown:
    description: after an attack the cooldown restarts in full, with no carry-over (unitWeapons.cpp)
    levels:
      carry:
      restart:
        world.yaml: {weapons.cooldown_reset: restart}
  decoder:
    description: FastEcslent's chromosome decoder, least significant bit first, k (max - min) / 2^n, fields c / x^e (gameMgr.cpp)
    levels:
      paper:
      fastecslent:
        world.yaml: {chromosome.decoder: fastecslent}
  arrival:
    description: within 141 units of the influence-map target, heading and altitude are held (micro.cpp done())
    levels:
      none:
      coast:
        world.yaml: {motion.arrival: coast}
design:
  kind: fractional
  # The 32 cells are a full factorial in the five base factors; each other
  # factor follows a product of them. Every word of the defining relation
  # has four letters or more (resolution IV; checked when the file is read).
  base: [chain, speed, vertical, speeds, stats]
  generators:
    turn: chain*speed*stats
    targeting: chain*vertical*stats
    target_law: chain*speeds*stats
    influence_map: speed*vertical*stats
    baseline: speed*speeds*stats
    clouds: vertical*speeds*stats
    geometry: chain*speed*vertical
    heading: chain*speed*speeds
    cooldown: chain*vertical*speeds
    decoder: speed*vertical*speeds
    arrival: chain*speed*vertical*speeds*stats
  resolution: 4
