# Scenarios. A clump places units uniformly in the ball (center, radius); a
# cloud places them uniformly in the shell radius +/- thickness. Placements
# are drawn from the skirmish seed. `heading` is `random` (uniform on the
# sphere, the default) or a vector [x, y, z]. A cloud's `centring` is group
# (the shell around `center`, the paper's words) or ground (around the point
# of altitude 0 below `center`: FastEcslent's Spread ignores its centre).
scenarios:
  # Training scenario 1: the vulture clump on the left, the zealot clump on the right.
  clump-vs-clump:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [4000, 5000, 500], radius: 400}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [6000, 5000, 500], radius: 400}
  # Training scenario 2: a vulture clump surrounded by a spherical zealot cloud.
  zealot-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 500], radius: 100}
      - {side: opponent, type: FZealot, count: 30, shape: cloud, center: [5000, 5000, 500], radius: 400, thickness: 10, centring: group}
  # Training scenario 3: a zealot clump surrounded by a (small) vulture cloud.
  vulture-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: cloud, center: [5000, 5000, 500], radius: 400, thickness: 10, centring: group}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [5000, 5000, 500], radius: 200}
  # The paper's random scenarios: both sides uniform in one ball of radius 500.
  random:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 500], radius: 500}
      - {side: opponent, type: FZealot, count: 30, shape: clump, center: [5000, 5000, 500], radius: 500}
  # Mixed sides (beyond the paper, its "multiple unit types" future work):
  # each side 3 FVultures and 10 FZealots, in two clumps facing each other.
  mixed-clumps:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [4000, 5000, 500], radius: 400}
      - {side: player, type: FZealot, count: 10, shape: clump, center: [4000, 5000, 500], radius: 400}
      - {side: opponent, type: FVulture, count: 3, shape: clump, center: [6000, 5000, 500], radius: 400}
      - {side: opponent, type: FZealot, count: 10, shape: clump, center: [6000, 5000, 500], radius: 400}
  # A mixed clump inside a mixed spherical cloud.
  mixed-clump-in-cloud:
    groups:
      - {side: player, type: FVulture, count: 3, shape: clump, center: [5000, 5000, 500], radius: 200}
      - {side: player, type: FZealot, count: 10, shape: clump, center: [5000, 5000, 500], radius: 200}
      - {side: opponent, type: FVulture, count: 3, shape: cloud, center: [5000, 5000, 500], radius: 500, thickness: 10, centring: group}
      - {side: opponent, type: FZealot, count: 10, shape: cloud, center: [5000, 5000, 500], radius: 500, thickness: 10, centring: group}
