#!/usr/bin/python3
"""A hand-written vulture controller in Python, through the step API.

Each tick every vulture looks at its nearest living zealot: with its weapon
ready it flies at it, otherwise it flies away from it (kiting: the vulture
outranges and outruns the melee zealot). The zealots keep the baseline AI.
Prints the outcome beside the baseline vultures' on the same placements.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/step_controller.py --seeds 3
"""
import argparse

import numpy as np

import micro3d


def kite(obs, players, range_, cooldown_ready_below=0.15):
    """Desired directions [players, 3] from an observation."""
    pos, alive, cooldown = obs["positions"], obs["alive"], obs["cooldown"]
    enemies = np.nonzero(alive[players:])[0] + players
    directions = np.zeros((players, 3))
    if len(enemies) == 0:
        return directions
    for i in range(players):
        if not alive[i]:
            continue
        offsets = pos[enemies] - pos[i]
        distances = np.linalg.norm(offsets, axis=1)
        k = np.argmin(distances)
        toward = offsets[k] / max(distances[k], 1e-9)
        # close in while the weapon is (almost) ready or the enemy out of reach
        attack = cooldown[i] <= cooldown_ready_below or distances[k] > range_
        directions[i] = toward if attack else -toward
    return directions


def play(scenario, seed, controller=None):
    s = micro3d.Skirmish(scenario, seed)
    reach = {t["name"]: t["weapon_range"] for t in micro3d.Config().unit_types}["FVulture"]
    obs = s.observe()
    while not s.done:
        actions = None if controller is None else controller(obs, s.player_units, reach * 0.9)
        obs = s.step(actions)
    return s.outcome()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="vulture-cloud")
    parser.add_argument("--seeds", type=int, default=3)
    args = parser.parse_args()
    print(f"{'seed':>4}  {'controller':<10} {'ticks':>5} {'damage done':>11} {'survival':>8}")
    for seed in range(1, args.seeds + 1):
        for name, controller in [("baseline", None), ("kite.py", kite)]:
            o = play(args.scenario, seed, controller)
            print(f"{seed:>4}  {name:<10} {o.ticks:>5} {o.damage_done:>11.4f} {o.survival:>8.4f}")


if __name__ == "__main__":
    main()
