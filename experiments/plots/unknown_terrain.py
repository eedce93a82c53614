#!/usr/bin/env python3
"""Plot of `riskplan experiment unknown-terrain`.

    python3 experiments/plots/unknown_terrain.py --replans2d replans2d.csv --replans3d replans3d.csv
        --out unknown_terrain.png

Left: the empirical CDF of the per-replan search time of every planner on the 2-D MovingAI maps
(the searches' own timers); right: the same for the 3-D default world (thread CPU time per replan,
every planner on the same map updates). Log-scaled time axes. Lines starting with '#' describe
the run and are skipped.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from result_csv import read_rows  # noqa: E402


def cdf(ax, rows, column, title):
    names = []
    for r in rows:
        if r["planner"] not in names:
            names.append(r["planner"])
    for name in names:
        t = sorted(max(1e-3, float(r[column])) for r in rows if r["planner"] == name)
        if not t:
            continue
        y = [(i + 1) / len(t) for i in range(len(t))]
        ax.step(t, y, where="post", label="%s (%d replans)" % (name, len(t)))
    ax.set_xscale("log")
    ax.set_xlabel("time per replan (us)")
    ax.set_ylabel("fraction of replans")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    if names:
        ax.legend(fontsize=8, loc="lower right")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--replans2d", required=True)
    parser.add_argument("--replans3d", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.5))
    cdf(left, read_rows(args.replans2d), "search_us", "2-D MovingAI maps, unknown terrain")
    cdf(right, read_rows(args.replans3d), "cpu_us", "3-D default world, pose graph")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
