# A small version of paper-vultures for the demo and the tests: the same
# scenarios and operators, a smaller population, fewer generations and a
# 60-second tick limit.
experiment:
  name: quick
  description: A few minutes' worth of paper-vultures
  evolving_side: player
  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]
  fixed_controller: baseline
  placements: shared
  placement_seed: 1
  tick_limit: 600
ga:
  population: 16
  generations: 8
  crossover_probability: 0.9
  mutation_probability: 0.05
