import json

import numpy as np
import pytest

import micro3d
from conftest import CONFIGS, KITING, as_strings, random_chromosomes

CHROMOSOME = as_strings(random_chromosomes(1, seed=9))[0]

# (scenario, seed, Python arguments, the same as command-line options)
CASES = [
    ("clump-vs-clump", 7, {}, []),
    ("vulture-cloud", 3, {"params": KITING}, ["--params", KITING]),
    ("random", 12, {"chromosome": CHROMOSOME}, ["--chromosome", CHROMOSOME]),
    ("zealot-cloud", 1, {"opponent": KITING, "ticks": 150}, ["--opponent", KITING, "--ticks", 150]),
    ("mixed-clumps", 2, {}, []),
]


def assert_same_outcome(o, j):
    assert o.ticks == j["ticks"]
    assert o.seconds == j["seconds"]
    assert o.winner == j["winner"]
    assert o.damage_done == j["damage_done"]
    assert o.survival == j["survival"]
    for side, name in [(o.player, "player"), (o.opponent, "opponent")]:
        for key in ["units", "alive", "kills", "damage_dealt", "total_hp"]:
            assert getattr(side, key) == j[name][key], (name, key)


@pytest.mark.parametrize("scenario,seed,kwargs,options", CASES)
def test_outcome_equals_micro3d_simulate(cli, scenario, seed, kwargs, options):
    j = json.loads(cli.ok("simulate", "--scenario", scenario, "--seed", seed, *options, "--json"))
    o = micro3d.simulate(scenario, seed=seed, **kwargs)
    assert_same_outcome(o, j)
    assert o.positions is None and o.metadata is None  # not recorded


def test_a_fight_happens():
    o = micro3d.simulate("vulture-cloud", seed=3, params=KITING)
    assert o.player.damage_dealt > 0 and o.opponent.units > 0
    assert 0 < o.damage_done <= 1 and 0 <= o.survival <= 1


@pytest.mark.parametrize("scenario,seed,kwargs,options", CASES[:3])
def test_recorded_replay_is_the_command_lines_byte_for_byte(cli, tmp_path, scenario, seed,
                                                            kwargs, options):
    ours, theirs = tmp_path / "python.m3r", tmp_path / "cli.m3r"
    o = micro3d.simulate(scenario, seed=seed, record=ours, **kwargs)
    cli.ok("simulate", "--scenario", scenario, "--seed", seed, *options, "--record", theirs)
    assert ours.read_bytes() == theirs.read_bytes()

    frames, units = o.ticks + 1, o.player.units + o.opponent.units
    assert o.positions.shape == (frames, units, 3) and o.positions.dtype == np.float64
    assert o.velocities.shape == o.headings.shape == (frames, units, 3)
    assert o.hp.shape == o.cooldown.shape == o.alive.shape == (frames, units)
    assert o.alive.dtype == bool
    assert o.alive[-1, :o.player.units].sum() == o.player.alive
    assert o.alive[-1, o.player.units:].sum() == o.opponent.alive
    assert np.allclose(np.linalg.norm(o.headings, axis=2), 1)
    assert list(o.unit_side) == [0] * o.player.units + [1] * o.opponent.units
    # every death and every point of damage is in the events
    assert len(o.deaths) == units - o.player.alive - o.opponent.alive
    dealt = o.shots["damage"][o.unit_side[o.shots["shooter"]] == 0].sum()
    assert dealt == pytest.approx(o.player.damage_dealt)
    assert len(o.hits) == (o.shots["damage"] > 0).sum()
    for d in o.deaths:
        assert o.alive[d["tick"] - 1, d["unit"]] and not o.alive[d["tick"], d["unit"]]

    # read back: the same outcome and metadata, arrays within the replay's grid
    r = micro3d.read_replay(ours)
    assert (r.ticks, r.winner, r.damage_done, r.survival) == (o.ticks, o.winner, o.damage_done,
                                                              o.survival)
    assert r.player.alive == o.player.alive and r.opponent.kills == o.opponent.kills
    assert r.metadata == o.metadata
    assert r.metadata["scenario"] == scenario and r.metadata["seed"] == seed
    assert r.metadata["inputs"]["units.yaml"] == (CONFIGS / "units.yaml").read_text()
    assert np.abs(r.positions - o.positions).max() <= 1 / 512
    assert np.array_equal(r.alive, o.alive)
    assert np.array_equal(r.deaths, o.deaths)
    assert np.array_equal(r.shots[["tick", "shooter", "target"]],
                          o.shots[["tick", "shooter", "target"]])
    assert np.abs(r.hp - o.hp).max() <= 1 / 256  # hp_bits 8


def test_record_true_keeps_arrays_without_a_file(tmp_path):
    o = micro3d.simulate("clump-vs-clump", seed=7, record=True)
    plain = micro3d.simulate("clump-vs-clump", seed=7)
    assert (o.ticks, o.damage_done, o.survival) == (plain.ticks, plain.damage_done,
                                                    plain.survival)
    assert o.positions.shape[0] == o.ticks + 1
    assert o.metadata["program"].startswith("micro3d ")


def test_bad_input_raises_the_command_lines_message(cli, tmp_path, broken_configs):
    cases = [
        ({"scenario": "nope"}, ["--scenario", "nope"]),
        ({"scenario": "random", "chromosome": "0" * 225},
         ["--scenario", "random", "--chromosome", "0" * 225]),
        ({"scenario": "mixed-clumps", "chromosome": "0" * 226 * 3},
         ["--scenario", "mixed-clumps", "--chromosome", "0" * 226 * 3]),
        ({"scenario": "random", "params": tmp_path / "none.yaml"},
         ["--scenario", "random", "--params", tmp_path / "none.yaml"]),
        ({"scenario": "random", "config": broken_configs},
         ["--scenario", "random", "--config-dir", broken_configs]),
        ({"scenario": "random", "record": tmp_path / "no" / "x.m3r"},
         ["--scenario", "random", "--record", tmp_path / "no" / "x.m3r"]),
    ]
    for kwargs, options in cases:
        scenario = kwargs.pop("scenario")
        with pytest.raises(micro3d.InputError) as e:
            micro3d.simulate(scenario, **kwargs)
        assert str(e.value) == cli.error("simulate", *options), options


def test_read_replay_refuses_a_damaged_file_as_replay_info_does(cli, tmp_path):
    path = tmp_path / "r.m3r"
    micro3d.simulate("clump-vs-clump", seed=7, record=path)
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x40
    path.write_bytes(bytes(data))
    with pytest.raises(micro3d.ReplayError) as e:
        micro3d.read_replay(path)
    assert isinstance(e.value, micro3d.InputError)
    assert str(e.value) == cli.error("replay", "verify", path)


def test_render_writes_a_still(renderer, tmp_path):
    replay = tmp_path / "r.m3r"
    micro3d.simulate("clump-vs-clump", seed=7, record=replay)
    out = micro3d.render(replay, tmp_path / "still.png", frame=2.0, size="320x180",
                         renderer=renderer)
    assert out == str(tmp_path / "still.png")
    assert (tmp_path / "still.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(micro3d.InputError, match="missing.m3r"):
        micro3d.render(tmp_path / "missing.m3r", tmp_path / "x.png", frame=0,
                       renderer=renderer)
