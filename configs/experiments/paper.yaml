# `micro3d experiment paper` (docs/EXPERIMENT.md): not an experiment file but
# the pipeline that runs them, at each scale (--scale).
paper:
  # The experiment's own statistics (random chromosomes, random scenarios)
  # draw from this seed, apart from every run's; `micro3d evaluate --seed`
  # with it draws the same chromosomes and scenarios.
  statistics_seed: 2026
  scales:
    full:                     # the paper's budget
      experiment: paper-vultures.yaml   # the vultures' experiment
      # The opponent chain (--chain overrides it):
      #   baseline: the ten vulture runs against the baseline zealots; the
      #             zealot run against P_last's member with the most damage done.
      #   paper:    one vulture run (seed 1) against the baseline zealots; the
      #             zealot run against its front's member with the most damage
      #             done; the ten vulture runs against the zealot run's front
      #             member with the most damage done ("manual co-evolution").
      chain: baseline
      seeds: 10
      random_chromosomes: 3750
      random_scenarios: 100
      plot_every: 5           # generations between the plotted fronts
    screen:                   # the fidelity sweep's cells (configs/sweeps/fidelity.yaml, docs/SWEEP.md)
      # The paper's runs (population 50, 75 generations) with fewer of them:
      # two vulture runs, 300 random chromosomes on 50 random scenarios. A
      # cell costs about a tenth of the full scale, so 32 cells fit in an
      # hour on two cores; the best cells are then confirmed at full scale.
      experiment: paper-vultures.yaml
      chain: baseline
      seeds: 2
      random_chromosomes: 300
      random_scenarios: 50
      plot_every: 5
    random-screen:            # random chromosomes alone, for a sweep of the readings on C4 and C5
      # (`micro3d sweep --experiment random-chromosomes --scale random-screen`,
      # docs/SWEEP.md): 200 random chromosomes on the training maps and on
      # 20 random scenarios, about a minute a cell on two cores. Nothing is
      # evolved at this scale; its seeds and plots are unused.
      experiment: paper-vultures.yaml
      chain: baseline
      seeds: 1
      random_chromosomes: 200
      random_scenarios: 20
      plot_every: 5
    quick:                    # the same pipeline in minutes (the demo, the tests)
      experiment: quick.yaml
      chain: baseline
      seeds: 2
      random_chromosomes: 40
      random_scenarios: 6
      plot_every: 2
