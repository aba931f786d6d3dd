# gameMgr.cpp's scenarios, 3 vultures against 25 zealots, in micro3d's
# coordinates: FastEcslent's (x, altitude, z) is (5000 + x, 5000 + z,
# altitude) here. Clump: a cube of half-side 100 (`shape: cube`; FastEcslent
# draws integer offsets, here uniform). Spread: FastEcslent's shell of
# radius 500 with integer jitter and lattice directions (`shape: spread`,
# thickness 10 = its `spread`), around its origin whatever the centre it is
# given (`centring: ground`). Every unit starts heading +x (ent.cpp never
# sets the rotation from the random yaw).
scenarios:
  # TwoClumps: clumps at (-250, 400, 0) and (250, 400, 0), vultures on the left.
  clump-vs-clump:
    groups:
      - {side: player, type: FVulture, count: 3, shape: cube, center: [4750, 5000, 400], half_side: 100, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 25, shape: cube, center: [5250, 5000, 400], half_side: 100, heading: [1, 0, 0]}
  # ClumpSpread with the vultures clumped at (0, 400, 0), the zealots spread.
  zealot-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: cube, center: [5000, 5000, 400], half_side: 100, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 25, shape: spread, center: [5000, 5000, 400], radius: 500, thickness: 10, centring: ground, heading: [1, 0, 0]}
  # ClumpSpread with the zealots clumped, the vultures spread.
  vulture-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: spread, center: [5000, 5000, 400], radius: 500, thickness: 10, centring: ground, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 25, shape: cube, center: [5000, 5000, 400], half_side: 100, heading: [1, 0, 0]}
  # FastEcslent has no random scenario: the paper's (one ball of radius 500).
  random:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 400], radius: 500, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 25, shape: clump, center: [5000, 5000, 400], radius: 500, heading: [1, 0, 0]}
