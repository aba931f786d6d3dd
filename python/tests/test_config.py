import numpy as np
import pytest

import micro3d
from conftest import CONFIGS


def test_default_config_is_the_source_trees():
    c = micro3d.Config()
    assert c.dir == str(CONFIGS)
    assert {"clump-vs-clump", "zealot-cloud", "vulture-cloud", "random"} <= set(c.scenarios)
    names = [t["name"] for t in c.unit_types]
    assert "FVulture" in names and "FZealot" in names
    vulture = c.unit_types[names.index("FVulture")]
    assert vulture["weapon_range"] > 0 and vulture["max_hp"] > 0
    assert c.dt > 0 and c.tick_limit > 0


def test_profile_dir_and_path_like():
    profile = micro3d.Config(CONFIGS / "paper-words")
    assert profile.dir == str(CONFIGS / "paper-words")
    assert profile.scenarios == micro3d.Config(str(CONFIGS / "paper-words")).scenarios


def test_composition_lists_types_in_block_order():
    c = micro3d.Config()
    mixed = c.composition("mixed-clumps")
    assert list(mixed["player"].items()) == [("FVulture", 3), ("FZealot", 10)]
    assert list(mixed["opponent"].items()) == [("FVulture", 3), ("FZealot", 10)]


def test_broken_yaml_raises_the_command_lines_message(cli, broken_configs):
    with pytest.raises(micro3d.InputError) as e:
        micro3d.Config(broken_configs)
    expected = cli.error("simulate", "--scenario", "clump-vs-clump", "--config-dir",
                         broken_configs)
    assert str(e.value) == expected
    assert "units.yaml" in expected and "hpp" in expected
    assert isinstance(e.value, ValueError)


def test_missing_dir_raises_input_error(tmp_path, cli):
    with pytest.raises(micro3d.InputError) as e:
        micro3d.Config(tmp_path / "none")
    assert str(e.value) == cli.error("simulate", "--scenario", "clump-vs-clump", "--config-dir",
                                     tmp_path / "none")


def chromosome(c_codes, e_codes, im_codes):
    """226 bits from each field's c (12 bits) and e (4 bits) codes and the
    influence map's r, I_f, w1, w2, w3 codes (4, 4, 3, 3, 4 bits)."""
    bits = ""
    for c, e in zip(c_codes, e_codes):
        bits += format(c, "012b") + format(e, "04b")
    for code, width in zip(im_codes, (4, 4, 3, 3, 4)):
        bits += format(code, f"0{width}b")
    assert len(bits) == 226
    return bits


def test_decode_maps_each_gene_as_the_paper_reads_it():
    c_codes = [0, 4095, 2047, 1, 100, 200, 300, 400, 500, 600, 700, 800, 4094]
    e_codes = [0, 15, 7, 8, 1, 2, 3, 4, 5, 6, 9, 10, 11]
    d = micro3d.decode(chromosome(c_codes, e_codes, [15, 15, 7, 7, 15]))
    assert d["target"] == "influence-map"
    assert list(d["fields"]) == [
        "friend_distance_attract", "friend_distance_repel", "enemy_distance_attract",
        "enemy_distance_repel", "friend_health_attract", "friend_health_repel",
        "enemy_health_attract", "enemy_health_repel", "friend_cooldown_attract",
        "friend_cooldown_repel", "enemy_cooldown_attract", "enemy_cooldown_repel", "target"]
    for (c, e), cc, ec in zip(d["fields"].values(), c_codes, e_codes):
        assert c == pytest.approx(-10000 + 20000 * cc / 4095, abs=1e-9)
        assert e == -7 + ec
    assert d["fields"]["friend_distance_attract"] == (-10000.0, -7.0)
    assert d["fields"]["friend_distance_repel"] == (10000.0, 8.0)
    assert d["influence_map"] == {"radius": 8, "falloff": 1.0, "w_health": 1.0,
                                  "w_cooldown": 1.0, "w_const": 8.0}
    low = micro3d.decode(chromosome([0] * 13, [0] * 13, [1, 0, 0, 0, 0]))
    assert low["influence_map"]["radius"] == 1  # code 1 of 15 onto 0..8, rounded half up


def test_decode_takes_arrays_and_blocks():
    bits = chromosome(list(range(13)), list(range(13)), [3, 4, 5, 6, 7])
    array = np.array([int(b) for b in bits], dtype=np.uint8)
    assert micro3d.decode(array) == micro3d.decode(bits)
    assert micro3d.decode(array.astype(bool)) == micro3d.decode(bits)
    two = micro3d.decode(bits + "1" * 226)
    assert isinstance(two, list) and two[0] == micro3d.decode(bits)
    assert two[1]["fields"]["target"] == (10000.0, 8.0)


def test_decode_follows_the_profiles_reading():
    bits = chromosome(list(range(13)), list(range(13)), [3, 4, 5, 6, 7])
    paper = micro3d.decode(bits)
    engine = micro3d.decode(bits, config=CONFIGS / "fastecslent")
    assert engine != paper  # FastEcslent's decoder reads the genes differently


def test_decode_refuses_bad_chromosomes():
    with pytest.raises(micro3d.InputError, match="^chromosome: expected a multiple of 226 "
                       "characters of 0/1 \\(one block per unit type\\), got 225$"):
        micro3d.decode("0" * 225)
    with pytest.raises(micro3d.InputError, match="^chromosome: character 3 is not 0 or 1$"):
        micro3d.decode(np.array([0, 1, 2] + [0] * 223))
    with pytest.raises(TypeError):
        micro3d.decode(np.zeros((2, 226), dtype=np.uint8))
