#!/usr/bin/python3
"""A DEAP run of the paper's budget against `micro3d evolve`, timed.

Both evolve vultures on configs/experiments/paper-vultures.yaml's training
scenarios against the baseline with the same budget (population 50,
generations 0 to 74: 3750 evaluations) and the same evaluation threads:
`micro3d evolve` (its run directory in a temporary folder) and
examples/python/evolve_deap.py (DEAP's NSGA-II, each generation scored in
one micro3d.evaluate call). They alternate, ROUNDS times each, in one
session, so both see the same machine; each time is the whole program's
wall time, start-up included, beside its CPU time (user + system, every
thread: what a shared machine's load disturbs less). Prints a Markdown
table. The two evolve different populations (DEAP's random streams are
its own), so their skirmishes, whose lengths depend on the behaviour
evolved, are not the same work to the tick.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/deap_vs_evolve.py \\
        --threads 2 --rounds 2 [--micro3d build/app/micro3d]
"""
import argparse
import os
import pathlib
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import micro3d

HERE = pathlib.Path(__file__).resolve().parent


def main():
    build = pathlib.Path(micro3d.__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--generations", type=int, default=75,
                        help="generations in all, generation 0 included (the paper's: 75)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--micro3d", default=str(build / "app" / "micro3d"))
    args = parser.parse_args()

    experiment = HERE.parent.parent / "configs" / "experiments" / "paper-vultures.yaml"
    args.population = 50  # the experiment's (`micro3d evolve` has no option for it)
    deap = [sys.executable, str(HERE / "evolve_deap.py"), "--population", str(args.population),
            "--generations", str(args.generations - 1), "--seed", str(args.seed), "--threads",
            str(args.threads)]
    times = {"micro3d evolve": [], "DEAP + micro3d.evaluate": []}
    cpu = {name: [] for name in times}

    def run(name, command, **kwargs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        done = subprocess.run(command, check=True, **kwargs)
        times[name].append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu[name].append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        return done

    inside = []  # DEAP's seconds in micro3d.evaluate
    loads = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            loads.append(os.getloadavg()[0])
            out = pathlib.Path(tmp) / f"run{r}"
            run("micro3d evolve",
                [args.micro3d, "evolve", "--config", str(experiment), "--out", str(out), "--seed",
                 str(args.seed), "--threads", str(args.threads), "--generations",
                 str(args.generations), "--quiet"], stdout=subprocess.DEVNULL)
            text = run("DEAP + micro3d.evaluate", deap, capture_output=True, text=True).stdout
            evaluations, seconds = re.search(r"^(\d+) evaluations in ([\d.]+) s", text,
                                             re.M).groups()
            inside.append(float(seconds))
            expected = args.population * args.generations
            if int(evaluations) != expected:
                sys.exit(f"DEAP made {evaluations} evaluations, not {expected}")
    loads.append(os.getloadavg()[0])
    reference = statistics.median(times["micro3d evolve"])
    cpu_reference = statistics.median(cpu["micro3d evolve"])
    print(f"population {args.population}, {args.generations} generations "
          f"({args.population * args.generations} evaluations), {args.threads} threads, "
          f"{args.rounds} rounds, load average {min(loads):.1f} to {max(loads):.1f}")
    print("| run | wall time, median (each round) | / micro3d evolve | CPU time, median "
          "(each round) | / micro3d evolve |")
    print("|---|---|---|---|---|")
    for name, values in times.items():
        each = ", ".join(f"{v:.1f}" for v in values)
        each_cpu = ", ".join(f"{v:.1f}" for v in cpu[name])
        print(f"| {name} | {statistics.median(values):.1f} s ({each}) | "
              f"{statistics.median(values) / reference:.3f} | "
              f"{statistics.median(cpu[name]):.1f} s ({each_cpu}) | "
              f"{statistics.median(cpu[name]) / cpu_reference:.3f} |")
    each = ", ".join(f"{v:.1f}" for v in inside)
    print(f"| of which in micro3d.evaluate (wall) | {statistics.median(inside):.1f} s ({each}) | "
          f"{statistics.median(inside) / reference:.3f} | | |")

if __name__ == "__main__":
    main()
