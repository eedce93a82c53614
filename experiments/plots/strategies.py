#!/usr/bin/env python3
"""Thesis fig. 6.2 from `riskplan experiment strategies` tables.

    python3 experiments/plots/strategies.py --missions missions.csv --goals goals.csv --out P.png

Box plots per strategy of the traversal time, energy, first-plan cost and expansions of every
reached goal, and a bar chart of the failure rate (crashes per attempted goal, with a Wilson 95 %
interval). Lines starting with '#' describe the run and are skipped.
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from result_csv import read_rows  # noqa: E402

STRATEGIES = ["2d", "3d", "risk", "prior", "smooth"]


def wilson(k, n, z=1.96):
    if n == 0:
        return 0.0, 0.0, 0.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return p, max(0.0, c - h), min(1.0, c + h)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--missions", required=True)
    parser.add_argument("--goals", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    missions = read_rows(args.missions)
    goals = [g for g in read_rows(args.goals) if g["outcome"] == "reached"]
    names = [s for s in STRATEGIES if any(m["strategy"] == s for m in missions)]

    measures = [("time_s", "traversal time per goal (s)", 1.0),
                ("energy_j", "energy per goal (kJ)", 1e-3),
                ("first_plan_cost", "first plan cost (own objective)", 1.0),
                ("expansions", "expansions per goal", 1.0)]
    fig, axes = plt.subplots(1, 5, figsize=(19, 4))
    for ax, (column, title, scale) in zip(axes, measures):
        data = [[float(g[column]) * scale for g in goals if g["strategy"] == s] for s in names]
        ax.boxplot([d if d else [float("nan")] for d in data], labels=names, showmeans=True)
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    ax = axes[4]
    rates, lows, highs = [], [], []
    for s in names:
        k = sum(int(m["crashes"]) for m in missions if m["strategy"] == s)
        n = sum(int(m["goals_attempted"]) for m in missions if m["strategy"] == s)
        p, lo, hi = wilson(k, n)
        rates.append(p)
        lows.append(p - lo)
        highs.append(hi - p)
    ax.bar(names, rates, yerr=[lows, highs], capsize=4, color="tab:red", alpha=0.7)
    ax.set_title("failure rate (crashes / attempted goal)")
    ax.grid(axis="y", alpha=0.3)
    fig.suptitle("strategies: %d missions per strategy (goals reached: box = quartiles, "
                 "triangle = mean)" % (len(missions) // max(1, len(names))))
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
