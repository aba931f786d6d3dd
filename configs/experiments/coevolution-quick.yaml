# A small co-evolution for the tests and a first look: the same scenarios,
# sampling and operators as coevolution.yaml, small populations, a few
# generations and a 30-second tick limit.
coevolution:
  name: coevolution-quick
  description: A minute's worth of coevolution.yaml
  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]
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
