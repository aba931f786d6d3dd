# The shipped default under other draws: other training maps (both
# experiments' placement_seed) and other random chromosomes and random
# scenarios (paper.statistics_seed), at the screen scale. Nothing in the
# model changes, so what differs between the cells is the screen's own
# noise: the size a reading's effect must exceed before a one-at-a-time
# cell (configs/sweeps/fidelity.yaml --plan one-at-a-time) or a factorial
# effect says anything (docs/RESULTS.md, "The screen's noise"). Cell 1 is
# configs/ as shipped, the fidelity screens' cell 1 to the last digit. The
# runs keep their seeds 1 and 2: on other maps their fitnesses, and so
# their whole evolution, differ from the first draw's.
#
#   micro3d sweep --design configs/sweeps/replicates.yaml --out runs/replicates
sweep:
  description: the default on other maps and other statistics draws
  experiment: paper
  scale: screen          # configs/experiments/paper.yaml: 2 seeds, 300 random chromosomes, 50 random scenarios
factors:
  draws:
    description: the training maps' placement seed and the statistics seed
    levels:
      first:
      second:
        experiments/paper-vultures.yaml: {experiment.placement_seed: 2}
        experiments/paper-zealots.yaml: {experiment.placement_seed: 2}
        experiments/paper.yaml: {paper.statistics_seed: 2027}
      third:
        experiments/paper-vultures.yaml: {experiment.placement_seed: 3}
        experiments/paper-zealots.yaml: {experiment.placement_seed: 3}
        experiments/paper.yaml: {paper.statistics_seed: 2028}
      fourth:
        experiments/paper-vultures.yaml: {experiment.placement_seed: 4}
        experiments/paper-zealots.yaml: {experiment.placement_seed: 4}
        experiments/paper.yaml: {paper.statistics_seed: 2029}
design:
  kind: full
