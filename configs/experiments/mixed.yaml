# Beyond the paper (its "multiple unit types" future work): a mixed side of
# 3 FVultures and 10 FZealots evolves against the same mix on the baseline
# AI. The chromosome holds one 226-bit block per type, FVulture's first
# (docs/MODEL.md, "Mixed sides"): 452 bits.
experiment:
  name: mixed
  description: 3 FVultures + 10 FZealots evolving against the same mix on the baseline AI
  evolving_side: player
  scenarios: [mixed-clumps, mixed-clump-in-cloud]
  fixed_controller: baseline
  placements: shared
  placement_seed: 1
ga:
  population: 50
  generations: 75
  crossover_probability: 0.9
  mutation_probability: 0.05
