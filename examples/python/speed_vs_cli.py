#!/usr/bin/python3
"""Evaluations per second: micro3d.evaluate against `micro3d evaluate`.

The same work both ways: N random 226-bit chromosomes (NumPy, seeded) on the
training scenarios against the baseline, with the same thread count; the
command line reads them from a file and writes --csv, Python gets them as a
[N, 226] uint8 array. The two alternate, ROUNDS times each, in one session,
so both see the same machine; each round's wall time covers the whole call
(the command's start-up, reading the configuration and the file; Python's
conversion of the array). Checks that both give the same numbers.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/speed_vs_cli.py \
        --count 300 --threads 2 --rounds 3 [--micro3d build/app/micro3d]
"""
import argparse
import csv
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import numpy as np

import micro3d


def main():
    here = pathlib.Path(micro3d.__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--scenarios", default="training")
    parser.add_argument("--micro3d", default=str(here / "app" / "micro3d"))
    args = parser.parse_args()

    x = np.random.default_rng(2027).integers(0, 2, size=(args.count, 226), dtype=np.uint8)
    with tempfile.TemporaryDirectory() as tmp:
        source = pathlib.Path(tmp) / "chromosomes.txt"
        source.write_text("".join("".join(map(str, row)) + "\n" for row in x))
        out = pathlib.Path(tmp) / "values.csv"
        command = [args.micro3d, "evaluate", "--chromosomes", str(source), "--scenarios",
                   args.scenarios, "--threads", str(args.threads), "--csv", str(out)]
        cli_rates, py_rates = [], []
        for _ in range(args.rounds):
            start = time.perf_counter()
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            cli_rates.append(args.count / (time.perf_counter() - start))
            start = time.perf_counter()
            values = micro3d.evaluate(x, scenarios=args.scenarios, threads=args.threads)
            py_rates.append(args.count / (time.perf_counter() - start))
        with open(out) as f:
            expected = np.array([[float(r["damage_done"]), float(r["survival"])]
                                 for r in csv.DictReader(f)])
    same = np.array_equal(values, expected)
    cli, py = statistics.median(cli_rates), statistics.median(py_rates)
    print(f"{args.count} chromosomes x {args.scenarios} scenarios, {args.threads} threads, "
          f"{args.rounds} rounds; load average {os.getloadavg()[0]:.2f}")
    print(f"micro3d evaluate: {cli:.1f} chromosomes/s (rounds: "
          f"{', '.join(f'{r:.1f}' for r in cli_rates)})")
    print(f"micro3d.evaluate: {py:.1f} chromosomes/s (rounds: "
          f"{', '.join(f'{r:.1f}' for r in py_rates)})")
    print(f"Python / command line: {py / cli:.3f}; the same numbers: {'yes' if same else 'NO'}")
    if not same:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
