# A small version of coevolution-mixed.yaml for `experiment coevolution
# --scale quick`: small populations, a few generations, a 30-second tick
# limit (as coevolution-quick.yaml).
coevolution:
  name: coevolution-mixed-quick
  description: A minute's worth of coevolution-mixed.yaml
  scenarios: [mixed-clumps, mixed-clump-in-cloud]
  placements: shared
  placement_seed: 1
  tick_limit: 300
  generations: 4
opponents:
  sample: 2
  sampling: shared
  hall_of_fame: 2
  hall_of_fame_choice: uniform
populations:
  player:
    population: 8
    crossover_probability: 0.9
    mutation_probability: 0.05
  opponent:
    population: 8
    crossover_probability: 0.9
    mutation_probability: 0.05
