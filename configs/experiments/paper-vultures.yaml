# The paper's first experiment: vultures evolve against the baseline zealots
# on the three training scenarios; population 50, 75 generations, two-point
# crossover 0.9, bit-flip mutation 0.05 per bit ("Pareto front evolution").
experiment:
  name: paper-vultures
  description: FVultures evolving against the baseline FZealots
  evolving_side: player
  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]
  fixed_controller: baseline
  # The three training scenarios are three maps ("we created three training
  # scenarios (or maps)"): units placed once, from placement_seed, the same in
  # every run, so the runs' fronts can be joined. Or: once (from each run's
  # seed), every-generation (fresh placements each generation).
  placements: shared
  placement_seed: 1
ga:
  population: 50
  generations: 75           # generation 0 (random) to 74
  crossover_probability: 0.9
  mutation_probability: 0.05
