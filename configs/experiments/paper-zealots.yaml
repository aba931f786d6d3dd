# The paper's second experiment: zealots evolve against an evolved vulture
# from the bottom right of a paper-vultures front (most damage done). The
# front file is the one `micro3d evolve --config paper-vultures.yaml --out
# runs/paper-vultures` writes; the path is relative to this file.
experiment:
  name: paper-zealots
  description: FZealots evolving against an evolved FVulture
  evolving_side: opponent
  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]
  fixed_controller: {front: ../../runs/paper-vultures/front.csv, member: most-damage-done}
  placements: shared        # the vultures' maps (paper-vultures.yaml)
  placement_seed: 1
ga:
  population: 50
  generations: 75
  crossover_probability: 0.9
  mutation_probability: 0.05
