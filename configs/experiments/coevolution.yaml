# Competitive co-evolution (docs/COEVOLUTION.md): the player's vultures and
# the opponent's zealots each evolve with NSGA-II for their own damage done
# and survival, every member tested on the paper's three training scenarios
# against the same opponents of the other side: a shared sample of its
# current population (Rosin and Belew 1997) and champions of earlier
# generations drawn from its hall of fame. Operators and sizes are the
# paper's for both populations.
coevolution:
  name: coevolution
  description: FVultures and FZealots co-evolving on the paper's training maps
  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]
  # The same three maps as the one-sided runs (paper-vultures.yaml), so the
  # co-evolved sides can be compared with them. Or: once, every-generation.
  placements: shared
  placement_seed: 1
  # 100 s of game time instead of world.yaml's 300: co-evolved sides often
  # keep their distance to the end, so nearly every game runs to the limit,
  # and a whole run at 3000 ticks takes about three times as long
  # (docs/PERFORMANCE.md, "Co-evolution").
  tick_limit: 1000
  generations: 75           # generation 0 (random) to 74
opponents:
  sample: 3                 # from the other side's current population
  sampling: shared          # shared (Rosin and Belew's shared sampling) | random
  hall_of_fame: 3           # champions of the other side's earlier generations
  hall_of_fame_choice: uniform   # uniform (Rosin and Belew) | latest
populations:
  player:
    population: 50
    crossover_probability: 0.9
    mutation_probability: 0.05
  opponent:
    population: 50
    crossover_probability: 0.9
    mutation_probability: 0.05
