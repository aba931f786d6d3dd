#!/usr/bin/python3
"""A replay's paths (seen from above) and each side's hit points over time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_replay.py \
        [REPLAY.m3r] -o replay.png

Without a replay it simulates one (the kiting vultures of
configs/controllers/kiting.yaml in vulture-cloud, seed 3) and plots that.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import micro3d  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
COLOURS = ["tab:blue", "tab:orange"]  # player, opponent: the renderer's colours


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("replay", nargs="?", help="a .m3r file (default: simulate one)")
    parser.add_argument("-o", "--out", default="replay.png", help="PNG or SVG to write")
    args = parser.parse_args()
    if args.replay:
        r = micro3d.read_replay(args.replay)
        title = args.replay
    else:
        r = micro3d.simulate("vulture-cloud", seed=3,
                             params=ROOT / "configs" / "controllers" / "kiting.yaml", record=True)
        title = "kiting vultures, vulture-cloud, seed 3"

    seconds = np.arange(r.positions.shape[0]) * r.metadata["dt"]
    types = [t["name"] for t in r.metadata["types"]]
    fig, (paths, hp) = plt.subplots(1, 2, figsize=(12, 5))
    # the opponent first, so the player's few paths are drawn on top
    for unit in sorted(range(r.positions.shape[1]), key=lambda u: -r.unit_side[u]):
        side = r.unit_side[unit]
        alive = r.alive[:, unit]
        last = np.nonzero(alive)[0][-1]  # its path ends where it died
        xy = r.positions[: last + 1, unit, :2]
        paths.plot(xy[:, 0], xy[:, 1], color=COLOURS[side], lw=1.2 if side == 0 else 0.6,
                   alpha=0.9 if side == 0 else 0.5)
        marker = "o" if alive[-1] else "x"
        paths.plot(*xy[-1], marker, color=COLOURS[side], ms=4)
    paths.set_aspect("equal")
    paths.set_xlabel("x")
    paths.set_ylabel("y")
    paths.set_title("paths from above (x: died)")
    for side, name in enumerate(["player", "opponent"]):
        units = r.unit_side == side
        kinds = sorted({types[t] for t in r.unit_type[units]})
        total = r.hp[:, units].sum(axis=1)
        hp.plot(seconds, total / total[0], color=COLOURS[side],
                label=f"{name} ({', '.join(kinds)}): {units.sum()} units")
    hp.set_xlabel("game time (s)")
    hp.set_ylabel("hit points left (share of the start)")
    hp.set_ylim(0, 1.05)
    hp.legend()
    hp.set_title(f"damage done {r.damage_done:.3f}, survival {r.survival:.3f}")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
