import csv
import threading
import time

import numpy as np
import pytest

import micro3d
from conftest import CONFIGS, KITING, as_strings, random_chromosomes


def cli_csv(cli, tmp_path, chromosomes, *options):
    """(damage done, survival) of `micro3d evaluate --chromosomes FILE --csv`."""
    source = tmp_path / "chromosomes.txt"
    source.write_text("\n".join(as_strings(chromosomes)) + "\n")
    out = tmp_path / "values.csv"
    cli.ok("evaluate", "--chromosomes", source, "--csv", out, *options)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert [r["chromosome"] for r in rows] == as_strings(chromosomes)
    # exact decimals: each reads back to the very double
    return np.array([[float(r["damage_done"]), float(r["survival"])] for r in rows])


@pytest.mark.parametrize("threads", [1, 2])
def test_training_scenarios_equal_the_command_lines_csv(cli, tmp_path, threads):
    x = random_chromosomes(6)
    expected = cli_csv(cli, tmp_path, x, "--scenarios", "training", "--threads", threads)
    got = micro3d.evaluate(x, threads=threads)
    assert got.shape == (6, 2) and got.dtype == np.float64
    assert np.array_equal(got, expected)
    assert (got > 0).any()  # the numbers are scores, not zeros
    assert np.array_equal(micro3d.evaluate(as_strings(x), threads=threads), expected)


def test_random_scenarios_seed_and_opponent_equal_the_command_line(cli, tmp_path):
    x = random_chromosomes(4, seed=11)
    expected = cli_csv(cli, tmp_path, x, "--scenarios", "random:3", "--seed", 7,
                       "--opponent", KITING, "--threads", 2)
    got = micro3d.evaluate(x, scenarios="random:3", seed=7, opponent=KITING, threads=2)
    assert np.array_equal(got, expected)
    assert not np.array_equal(got, micro3d.evaluate(x, scenarios="random:3", seed=8, threads=2))


@pytest.mark.parametrize("scenarios,seed", [("training", 5), ("random:2", 9)])
def test_random_chromosomes_equal_the_command_lines_random(cli, tmp_path, scenarios, seed):
    out = tmp_path / "values.csv"
    cli.ok("evaluate", "--random", 12, "--seed", seed, "--scenarios", scenarios, "--threads", 2,
           "--csv", out)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    expected = np.array([[float(r["damage_done"]), float(r["survival"])] for r in rows])
    got = micro3d.evaluate(random=12, seed=seed, scenarios=scenarios, threads=2)
    assert got.shape == (12, 2) and np.array_equal(got, expected)
    x = micro3d.random_chromosomes(12, seed=seed)
    assert x.shape == (12, 226) and x.dtype == np.uint8
    assert as_strings(x) == [r["chromosome"] for r in rows]
    assert np.array_equal(micro3d.evaluate(x, seed=seed, scenarios=scenarios), expected)
    assert not np.array_equal(micro3d.random_chromosomes(12, seed=seed + 1), x)


def test_random_needs_a_count_and_no_chromosomes():
    with pytest.raises(micro3d.InputError, match="^give one of chromosomes or random=N$"):
        micro3d.evaluate()
    with pytest.raises(micro3d.InputError, match="^give one of chromosomes or random=N$"):
        micro3d.evaluate(random_chromosomes(2), random=2)
    for bad in (0, -3, 10000001):
        with pytest.raises(micro3d.InputError,
                           match=rf"^random: {bad} is not a count from 1 to 10000000$"):
            micro3d.evaluate(random=bad)
        with pytest.raises(micro3d.InputError, match=rf"^random: {bad} is not a count"):
            micro3d.random_chromosomes(bad)


def test_profile_config_equals_the_command_line(cli, tmp_path):
    x = random_chromosomes(3, seed=2)
    profile = CONFIGS / "paper-words"
    expected = cli_csv(cli, tmp_path, x, "--scenarios", "training", "--config-dir", profile)
    assert np.array_equal(micro3d.evaluate(x, config=micro3d.Config(profile)), expected)
    assert np.array_equal(micro3d.evaluate(x, config=profile), expected)


def location_free(message, location):
    assert message.startswith(location + ": "), message
    return message[len(location) + 2:]


def test_a_225_bit_chromosome_raises_the_command_lines_message(cli, tmp_path):
    source = tmp_path / "short.txt"
    source.write_text("0" * 225 + "\n")
    expected = cli.error("evaluate", "--chromosomes", source, "--scenarios", "training")
    with pytest.raises(micro3d.InputError) as e:
        micro3d.evaluate(["0" * 225])
    # The command line names the file and line, Python the list index.
    assert location_free(str(e.value), "chromosomes[0]") == location_free(expected, f"{source}:1")
    with pytest.raises(ValueError) as e2:
        micro3d.evaluate(np.zeros((2, 225), dtype=np.uint8))
    assert str(e2.value) == str(e.value)


def test_two_blocks_for_a_one_type_side_raise_the_command_lines_message(cli, tmp_path):
    source = tmp_path / "long.txt"
    source.write_text("0" * 452 + "\n")
    expected = cli.error("evaluate", "--chromosomes", source, "--scenarios", "training")
    with pytest.raises(micro3d.InputError) as e:
        micro3d.evaluate(np.zeros((1, 452), dtype=np.uint8))
    assert location_free(str(e.value), "chromosomes") == location_free(expected, str(source))


def test_unknown_scenarios_and_broken_yaml_raise_the_command_lines_message(
        cli, tmp_path, broken_configs):
    x = random_chromosomes(1)
    source = tmp_path / "one.txt"
    source.write_text(as_strings(x)[0] + "\n")
    for spec in ["trainig", "random:0", "random:x"]:
        with pytest.raises(micro3d.InputError) as e:
            micro3d.evaluate(x, scenarios=spec)
        assert str(e.value) == cli.error("evaluate", "--chromosomes", source, "--scenarios", spec)
    with pytest.raises(micro3d.InputError) as e:
        micro3d.evaluate(x, config=broken_configs)
    assert str(e.value) == cli.error("evaluate", "--chromosomes", source, "--scenarios",
                                     "training", "--config-dir", broken_configs)
    with pytest.raises(micro3d.InputError) as e:
        micro3d.evaluate(x, opponent=tmp_path / "missing.yaml")
    assert str(e.value) == cli.error("evaluate", "--chromosomes", source, "--scenarios",
                                     "training", "--opponent", tmp_path / "missing.yaml")


def test_the_gil_is_released_while_skirmishes_run():
    x = random_chromosomes(24, seed=3)
    done = threading.Event()
    result = {}

    def work():
        result["values"] = micro3d.evaluate(x, threads=1)
        done.set()

    worker = threading.Thread(target=work)
    spins = 0
    worker.start()
    time.sleep(0.05)
    spins_at_start = spins
    while not done.is_set():
        spins += 1  # Python runs here only while evaluate has let the GIL go
    worker.join()
    assert spins - spins_at_start > 1000
    assert result["values"].shape == (24, 2)
