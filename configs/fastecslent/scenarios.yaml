# The FastEcslent profile's scenarios: configs/scenarios.yaml with every
# cloud centred on the ground below its centre (`centring: ground`):
# gameMgr.cpp's Spread ignores its centre argument and uses the world's
# origin, 400 below the clumps it surrounds. Every unit starts heading +x:
# ent.cpp's reset sets the rotation to yaw 0 and nothing sets it from the
# random yaw Clump and Spread draw, and physics3D1 reads the heading back
# from that rotation. Placement and the other groups as configs/scenarios.yaml.
scenarios:
  # Training scenario 1: the vulture clump on the left, the zealot clump on the right.
  clump-vs-clump:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [4000, 5000, 500], radius: 400, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [6000, 5000, 500], radius: 400, heading: [1, 0, 0]}
  # Training scenario 2: a vulture clump surrounded by a spherical zealot cloud.
  zealot-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 500], radius: 100, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 30, shape: cloud, center: [5000, 5000, 500], radius: 400, thickness: 10, centring: ground, heading: [1, 0, 0]}
  # Training scenario 3: a zealot clump surrounded by a (small) vulture cloud.
  vulture-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: cloud, center: [5000, 5000, 500], radius: 400, thickness: 10, centring: ground, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [5000, 5000, 500], radius: 200, heading: [1, 0, 0]}
  # The paper's random scenarios: both sides uniform in one ball of radius 500.
  random:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 500], radius: 500, heading: [1, 0, 0]}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [5000, 5000, 500], radius: 500, heading: [1, 0, 0]}
