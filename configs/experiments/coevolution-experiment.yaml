# `micro3d experiment coevolution` (docs/COEVOLUTION.md, "experiment
# coevolution"): not an experiment file but the pipeline that runs them,
# at each scale (--scale). Files are relative to this one.
coevolution_experiment:
  # Random placements of the robustness table draw from this seed (the
  # k-th from stream 1000 + k, as `micro3d evaluate --scenarios random:N`).
  statistics_seed: 2026
  scales:
    full:
      coevolution: coevolution.yaml        # FVultures against FZealots, seeds 1..seeds
      seeds: 3
      mixed: coevolution-mixed.yaml        # mixed sides, seed 1
      vultures: paper-vultures.yaml        # one-sided: FVultures against the baseline; the
                                           # zealot run against its most-damage-done member
      mixed_reference: mixed.yaml          # one-sided mixed player against the baseline mix
      random_scenarios: 100                # robustness on random placements
      measures_every: 1                    # the champions of every N-th generation in ciao.csv
      reel_every: 10                       # the arms-race reel's generations: 0, 10, 20, ..., last
      reel_scenario: clump-vs-clump        # the reel's and the comparison's training scenario
    quick:
      coevolution: coevolution-quick.yaml
      seeds: 2
      mixed: coevolution-mixed-quick.yaml
      vultures: quick.yaml
      mixed_reference: mixed-quick.yaml
      random_scenarios: 6
      measures_every: 1
      reel_every: 1
      reel_scenario: clump-vs-clump
