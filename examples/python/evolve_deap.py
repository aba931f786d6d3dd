#!/usr/bin/python3
"""NSGA-II from DEAP evolving vultures, scored by micro3d.evaluate.

The genome is the paper's 226-bit chromosome; each generation's offspring
are scored in one micro3d.evaluate call (every core, the GIL released), on
the training scenarios of configs/experiments/paper-vultures.yaml against
the baseline zealots, exactly as `micro3d evolve` scores them. DEAP's own
NSGA-II (selNSGA2, selTournamentDCD) does the rest, with the paper's
operators: two-point crossover 0.9, bit-flip mutation 0.05 per bit.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/evolve_deap.py \
        --population 16 --generations 4 --seed 1

The paper's budget, the 3750 evaluations of `micro3d evolve` with
configs/experiments/paper-vultures.yaml (population 50, generations 0 to
74): --population 50 --generations 74. DEAP's crowded tournament takes a
multiple of 4; for other (even) sizes it is run on the population with
randomly chosen repeats appended to the next multiple of 4, and cut back.

This is DEAP's NSGA-II, not micro3d's (nsga2/): the same operators but
DEAP's tournament and random streams, so its fronts are not `micro3d
evolve`'s bit for bit.
"""
import argparse
import random
import time

import numpy as np
from deap import base, creator, tools

import micro3d


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=16,
                        help="an even number, at least 4 (the paper's: 50); default 16")
    parser.add_argument("--generations", type=int, default=4,
                        help="generations after the random one; default 4")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=None, help="default: every core")
    parser.add_argument("--config", default=None, help="a configs/ directory or profile")
    args = parser.parse_args()
    if args.population < 4 or args.population % 2:
        parser.error("--population must be an even number, at least 4")
    started = time.perf_counter()

    random.seed(args.seed)
    config = micro3d.Config(args.config)
    bits = 226

    creator.create("Fitness", base.Fitness, weights=(1.0, 1.0))  # both objectives maximised
    creator.create("Individual", list, fitness=creator.Fitness)
    toolbox = base.Toolbox()
    toolbox.register("bit", random.randint, 0, 1)
    toolbox.register("individual", tools.initRepeat, creator.Individual, toolbox.bit, bits)
    toolbox.register("population", tools.initRepeat, list, toolbox.individual)
    toolbox.register("mate", tools.cxTwoPoint)
    toolbox.register("mutate", tools.mutFlipBit, indpb=0.05)

    evaluations = 0
    seconds = 0.0

    def score(individuals):
        nonlocal evaluations, seconds
        todo = [ind for ind in individuals if not ind.fitness.valid]
        if not todo:
            return
        start = time.perf_counter()
        values = micro3d.evaluate(np.array(todo, dtype=np.uint8), threads=args.threads,
                                  config=config)
        seconds += time.perf_counter() - start
        evaluations += len(todo)
        for ind, v in zip(todo, values):
            ind.fitness.values = (float(v[0]), float(v[1]))

    def select_parents(population):
        # selTournamentDCD takes a multiple of 4: repeats appended, then cut.
        pad = -len(population) % 4
        padded = population + random.sample(population, pad)
        return tools.selTournamentDCD(padded, len(padded))[:len(population)]

    population = toolbox.population(n=args.population)
    score(population)
    population = tools.selNSGA2(population, len(population))  # assigns crowding distances
    for generation in range(1, args.generations + 1):
        parents = select_parents(population)
        # Fresh individuals (a list copy, fitness unset) rather than
        # toolbox.clone's deepcopy: every offspring is scored anew anyway,
        # and deepcopy was DEAP's largest cost after evaluation.
        offspring = [creator.Individual(ind) for ind in parents]
        for a, b in zip(offspring[::2], offspring[1::2]):
            if random.random() <= 0.9:
                toolbox.mate(a, b)
            toolbox.mutate(a)
            toolbox.mutate(b)
            del a.fitness.values, b.fitness.values
        score(offspring)
        population = tools.selNSGA2(population + offspring, args.population)
        front = tools.sortNondominated(population, len(population), first_front_only=True)[0]
        best = np.array([ind.fitness.values for ind in front])
        print(f"generation {generation}: front of {len(front)}, best damage done "
              f"{best[:, 0].max():.4f}, best survival {best[:, 1].max():.4f}")

    front = tools.sortNondominated(population, len(population), first_front_only=True)[0]
    total = time.perf_counter() - started
    print(f"{evaluations} evaluations in {seconds:.1f} s of micro3d.evaluate "
          f"({evaluations / max(seconds, 1e-9):.1f} chromosomes/s); {total:.1f} s in all, "
          f"{total - seconds:.2f} s of it DEAP and the script")
    print("final front (damage done, survival, chromosome):")
    for ind in sorted(front, key=lambda i: i.fitness.values):
        print(f"  {ind.fitness.values[0]:.4f} {ind.fitness.values[1]:.4f} "
              f"{''.join(map(str, ind))}")


if __name__ == "__main__":
    main()
