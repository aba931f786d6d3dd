"""The examples of examples/python/ run and do what they say, at small budgets."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"


def run(script, *args):
    r = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)],
                       capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_deap_nsga2_evolves_vultures():
    pytest.importorskip("deap")
    out = run("evolve_deap.py", "--population", 8, "--generations", 2, "--seed", 1,
              "--threads", 2)
    assert "generation 2: front of" in out
    assert "24 evaluations" in out  # 8 at random, then 8 offspring a generation
    front = out.split("final front (damage done, survival, chromosome):\n")[1].splitlines()
    assert front and all(len(line.split()[2]) == 226 for line in front)


def test_deap_runs_a_population_that_is_not_a_multiple_of_four():
    pytest.importorskip("deap")
    out = run("evolve_deap.py", "--population", 6, "--generations", 1, "--seed", 2,
              "--threads", 2)
    assert "12 evaluations" in out  # the paper's 50 is such a size


def test_plot_of_a_replay(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "replay.png"
    run("plot_replay.py", "-o", out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_hand_written_controller_through_the_step_api():
    out = run("step_controller.py", "--seeds", 1).splitlines()
    baseline, kite = (line.split() for line in out[1:3])
    assert baseline[1] == "baseline" and kite[1] == "kite.py"
    assert float(kite[3]) > float(baseline[3])  # kiting deals more damage than the baseline
