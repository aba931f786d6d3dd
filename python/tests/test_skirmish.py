import numpy as np
import pytest

import micro3d
from conftest import CONFIGS, KITING, as_strings, random_chromosomes

KEYS = ["positions", "velocities", "headings", "speed", "hp", "cooldown", "alive", "im_target",
        "im_cell"]


def assert_same_state(a, b):
    assert a["tick"] == b["tick"]
    for key in KEYS:
        assert np.array_equal(a[key], b[key]), key  # bit for bit


@pytest.mark.parametrize("scenario,seed,kwargs", [
    ("vulture-cloud", 3, {"params": KITING}),
    ("random", 12, {"chromosome": as_strings(random_chromosomes(1, seed=9))[0]}),
    ("mixed-clumps", 2, {}),
])
def test_stepping_to_the_end_is_simulate(scenario, seed, kwargs):
    s = micro3d.Skirmish(scenario, seed, **kwargs)
    ticks = 0
    while not s.done:
        s.step()
        ticks += 1
    o = s.outcome()
    ref = micro3d.simulate(scenario, seed=seed, record=True, **kwargs)
    assert (o.ticks, o.winner, o.damage_done, o.survival) == (ref.ticks, ref.winner,
                                                              ref.damage_done, ref.survival)
    assert ticks == ref.ticks
    assert np.array_equal(s.observe()["positions"], ref.positions[-1])
    assert s.terminated != s.truncated


PROFILES = [CONFIGS, CONFIGS / "paper-words", CONFIGS / "fastecslent"]


def unit_limits(s, config):
    """Each player unit's max_speed and acceleration x dt."""
    types = micro3d.Config(config).unit_types
    kinds = s.unit_type[:s.player_units]
    return (np.array([types[k]["max_speed"] for k in kinds]),
            np.array([types[k]["acceleration"] * s.dt for k in kinds]))


@pytest.mark.parametrize("scenario,seed,kwargs", [
    ("vulture-cloud", 3, {"params": KITING}),
    ("random", 12, {"chromosome": as_strings(random_chromosomes(1, seed=9))[0]}),
    ("mixed-clump-in-cloud", 4, {}),
])
def test_the_fields_own_directions_as_actions_change_nothing(scenario, seed, kwargs):
    ref = micro3d.Skirmish(scenario, seed, **kwargs)
    driven = micro3d.Skirmish(scenario, seed, **kwargs)
    assert ref.field_directions is None
    assert_same_state(ref.observe(), driven.observe())
    while not ref.done:
        expected = ref.step()
        chosen = ref.field_directions
        assert chosen.shape == (ref.player_units, 3)
        got = driven.step(chosen.copy())
        assert_same_state(got, expected)
        assert np.array_equal(driven.field_directions, chosen)
    assert driven.done
    assert driven.outcome().damage_done == micro3d.simulate(scenario, seed=seed,
                                                            **kwargs).damage_done


@pytest.mark.parametrize("config", PROFILES, ids=["default", "paper-words", "fastecslent"])
@pytest.mark.parametrize("scenario,seed,kwargs", [
    ("vulture-cloud", 3, {"params": KITING}),
    ("random", 12, {"chromosome": as_strings(random_chromosomes(1, seed=9))[0]}),
])
def test_the_fields_own_directions_and_the_laws_speeds_change_nothing(config, scenario, seed,
                                                                       kwargs):
    ref = micro3d.Skirmish(scenario, seed, config=config, **kwargs)
    driven = micro3d.Skirmish(scenario, seed, config=config, **kwargs)
    assert ref.field_speeds is None
    max_speed, _ = unit_limits(ref, config)
    while not ref.done:
        expected = ref.step()
        speeds = ref.field_speeds
        assert speeds.shape == (ref.player_units,)
        assert ((speeds >= 0) & (speeds <= max_speed)).all()
        got = driven.step(np.column_stack([ref.field_directions, speeds]))
        assert_same_state(got, expected)
        assert np.array_equal(driven.field_speeds, speeds)
    assert driven.done and driven.outcome().damage_done == ref.outcome().damage_done


def hold_course(s, speed):
    """Actions: every player unit along its heading at `speed` (one per unit)."""
    n = s.player_units
    return np.column_stack([s.observe()["headings"][:n], np.broadcast_to(speed, (n,))])


@pytest.mark.parametrize("config", PROFILES[:2], ids=["default", "paper-words"])
def test_a_speed_of_zero_stops_a_unit_at_its_acceleration(config):
    s = micro3d.Skirmish("clump-vs-clump", 7, config=config)
    n = s.player_units
    max_speed, step = unit_limits(s, config)
    for _ in range(12):  # up to top speed along the heading
        s.step(hold_course(s, max_speed))
    speed = s.observe()["speed"][:n]
    assert np.allclose(speed, max_speed)
    ticks = int(np.ceil((max_speed / step).max())) + 1
    for _ in range(ticks):
        before = speed
        speed = s.step(hold_course(s, 0.0))["speed"][:n]
        # down by the acceleration each tick (the law alone would keep the top speed)
        assert np.allclose(speed, np.maximum(before - step, 0), atol=1e-9)
    assert (speed == 0).all()
    still = s.observe()["positions"][:n, :2]
    s.step(hold_course(s, 0.0))
    assert np.array_equal(s.observe()["positions"][:n, :2], still)


@pytest.mark.parametrize("config", PROFILES, ids=["default", "paper-words", "fastecslent"])
def test_half_the_top_speed_is_held(config):
    s = micro3d.Skirmish("clump-vs-clump", 7, config=config)
    n = s.player_units
    max_speed, _ = unit_limits(s, config)
    speeds = []
    for _ in range(40):
        # the fields' directions of the last tick (straight on at first)
        directions = s.field_directions
        if directions is None:
            directions = s.observe()["headings"][:n]
        speeds.append(s.step(np.column_stack([directions, max_speed / 2]))["speed"][:n])
    speeds = np.array(speeds[15:])
    # At half the top speed (a shot stops its shooter under on_fire: stop,
    # for the few ticks its acceleration takes to get back)
    assert (np.isclose(speeds, max_speed / 2, atol=1e-9).mean(axis=0) > 0.8).all()
    assert (speeds <= max_speed / 2 + 1e-9).all()
    # values past either end are clamped to [0, max_speed]
    fast = s.step(np.column_stack([s.observe()["headings"][:n], np.full(n, 1e6)]))["speed"][:n]
    assert (fast <= max_speed).all() and (fast > max_speed / 2).all()


def test_actions_steer_the_player_and_only_the_player():
    ref = micro3d.Skirmish("clump-vs-clump", 7)
    stop = micro3d.Skirmish("clump-vs-clump", 7)
    n = stop.player_units
    for _ in range(5):  # let both get up to speed under the baseline
        ref.step()
        stop.step()
    before = stop.observe()
    speeds = [before["speed"][:n]]
    for _ in range(10):
        ref.step()
        speeds.append(stop.step(np.zeros((n, 3)))["speed"][:n])
    speeds = np.array(speeds)
    # a zero direction asks for speed 0: the player's units slow down tick after tick
    assert (np.diff(speeds, axis=0) <= 0).all() and speeds[-1].sum() < speeds[0].sum()
    # their headings are kept
    assert np.array_equal(stop.observe()["headings"][:n], before["headings"][:n])
    assert not np.array_equal(stop.observe()["positions"][:n], ref.observe()["positions"][:n])


def test_a_direction_is_followed():
    # The paper-words profile's 3D heading turns up; the default's heading
    # stays horizontal while the altitude climbs toward the field's aim.
    for config, vertical_heading in ((CONFIGS / "paper-words", True), (CONFIGS, False)):
        s = micro3d.Skirmish("clump-vs-clump", 7, config=config)
        n = s.player_units
        up = np.tile([0.0, 0.0, 1.0], (n, 1))
        start = s.observe()["positions"][:n, 2]
        for _ in range(30):
            obs = s.step(up)
        assert (obs["positions"][:n, 2] > start).all()
        if vertical_heading:
            assert (obs["headings"][:n, 2] > 0.9).all()
        else:
            assert (obs["headings"][:n, 2] == 0).all()


def test_reset_places_the_units_again():
    s = micro3d.Skirmish("random", 5)
    first = s.observe()
    for _ in range(20):
        s.step()
    assert s.observe()["tick"] == 20
    assert_same_state(s.reset(), first)
    other = s.reset(seed=6)
    assert other["tick"] == 0 and s.seed == 6
    assert not np.array_equal(other["positions"], first["positions"])


def test_observation_shapes_and_units():
    s = micro3d.Skirmish("mixed-clumps", 2)
    obs = s.observe()
    units = len(s.unit_side)
    assert obs["positions"].shape == obs["velocities"].shape == (units, 3)
    assert obs["hp"].shape == obs["cooldown"].shape == obs["alive"].shape == (units,)
    assert obs["alive"].all() and obs["im_target"].shape == (2, 3)
    assert s.player_units == (s.unit_side == 0).sum() == 13
    names = [t["name"] for t in micro3d.Config().unit_types]
    assert {names[t] for t in s.unit_type[:13]} == {"FVulture", "FZealot"}


def test_bad_actions_are_refused():
    s = micro3d.Skirmish("clump-vs-clump", 7)
    n = s.player_units
    shape = rf"^actions: expected an array of shape \({n}, 3\) or \({n}, 4\), one desired "
    for wrong in (np.zeros((n + 1, 3)), np.zeros((n, 5)), np.zeros((n, 2)), np.zeros(n),
                  np.zeros((n, 4, 1))):
        with pytest.raises(micro3d.InputError, match=shape):
            s.step(wrong)
    bad = np.zeros((n, 3))
    bad[1, 2] = np.nan
    with pytest.raises(micro3d.InputError, match="^actions: row 1 is not finite$"):
        s.step(bad)
    for value in (np.nan, np.inf, -np.inf):
        bad = np.zeros((n, 4))
        bad[2, 3] = value
        with pytest.raises(micro3d.InputError, match="^actions: row 2 is not finite$"):
            s.step(bad)
    with pytest.raises(micro3d.InputError, match="^actions: expected an array"):
        s.step([["a", "b", "c", "d"]] * n)
    assert s.observe()["tick"] == 0  # a refused step takes no tick
    with pytest.raises(micro3d.InputError):
        micro3d.Skirmish("nope", 1)
