# Co-evolution of mixed sides (issue 13): both sides 3 FVultures + 10
# FZealots, each side's genome one 226-bit block per type (FVulture's
# first: 452 bits, docs/MODEL.md "Mixed sides"), on the two mixed maps.
# Everything else as coevolution.yaml: shared sampling, a hall of fame,
# the paper's operators and sizes for both populations.
coevolution:
  name: coevolution-mixed
  description: Mixed sides (3 FVultures + 10 FZealots each) co-evolving on the mixed maps
  scenarios: [mixed-clumps, mixed-clump-in-cloud]
  placements: shared
  placement_seed: 1
  tick_limit: 1000           # as coevolution.yaml: 100 s of game time
  generations: 75
opponents:
  sample: 3
  sampling: shared
  hall_of_fame: 3
  hall_of_fame_choice: uniform
populations:
  player:
    population: 50
    crossover_probability: 0.9
    mutation_probability: 0.05
  opponent:
    population: 50
    crossover_probability: 0.9
    mutation_probability: 0.05
