# A small version of mixed.yaml (the one-sided mixed reference of
# `experiment coevolution --scale quick`): the same scenarios, a smaller
# population, fewer generations and the 30-second tick limit of
# coevolution-mixed-quick.yaml.
experiment:
  name: mixed-quick
  description: A minute's worth of mixed.yaml
  evolving_side: player
  scenarios: [mixed-clumps, mixed-clump-in-cloud]
  fixed_controller: baseline
  placements: shared
  placement_seed: 1
  tick_limit: 300
ga:
  population: 16
  generations: 8
  crossover_probability: 0.9
  mutation_probability: 0.05
