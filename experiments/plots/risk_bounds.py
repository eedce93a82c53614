#!/usr/bin/env python3
"""Thesis fig. 3.6 and 3.7 from `riskplan experiment risk-bounds` tables.

    python3 experiments/plots/risk_bounds.py --paths paths.csv --grids grids.csv --out P.png

Left: the bounds 1 - exp(-R_E) <= R_P <= R_E (eq. 3.26) against R_E, with the sampled random
paths. Right: the mean over random grids of R_P(path minimising R_E) - R_P(path minimising R_P)
against the risk level, per objective, with 95 % intervals (normal approximation).
Lines starting with '#' describe the run and are skipped.
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from result_csv import read_rows  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--paths", required=True)
    parser.add_argument("--grids", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    paths = read_rows(args.paths)
    grids = read_rows(args.grids)

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    re = np.array([float(r["expected_failures"]) for r in paths])
    rp = np.array([float(r["failure_probability"]) for r in paths])
    top = max(1.0, float(np.percentile(re, 95))) if len(re) else 1.0
    x = np.linspace(0.0, top, 400)
    left.plot(x, x, color="tab:red", label="upper bound R_E")
    left.plot(x, 1.0 - np.exp(-x), color="tab:blue", label="lower bound 1 - exp(-R_E)")
    keep = re <= top
    left.scatter(re[keep], rp[keep], s=4, color="grey", alpha=0.5, label="random paths")
    left.axvline(0.1, color="black", lw=0.6, ls=":")
    left.set_xlabel("expected number of failures R_E")
    left.set_ylabel("failure probability R_P")
    left.set_title("fig. 3.6: bounds of R_P for a given R_E")
    left.legend(loc="upper left", fontsize=8)

    for objective, colour in (("risk", "tab:green"), ("distance+risk", "tab:purple")):
        by_level = {}
        for r in grids:
            if r["objective"] == objective:
                by_level.setdefault(float(r["level"]), []).append(
                    float(r["probability_difference"]))
        levels = sorted(by_level)
        if not levels:
            continue
        means, lows, highs = [], [], []
        for level in levels:
            d = np.array(by_level[level])
            m = float(d.mean())
            half = 1.96 * float(d.std(ddof=1)) / math.sqrt(len(d)) if len(d) > 1 else 0.0
            means.append(m)
            lows.append(m - half)
            highs.append(m + half)
        right.plot(levels, means, marker="o", color=colour, label=f"objective: {objective}")
        right.fill_between(levels, lows, highs, color=colour, alpha=0.2)
    right.axhline(1e-6, color="black", lw=0.6, ls=":", label="1e-6 (thesis)")
    right.set_xscale("log")
    right.set_yscale("symlog", linthresh=1e-9)
    right.set_xlabel("risk level (edge risks uniform in [0, level))")
    right.set_ylabel("mean R_P(P_E) - R_P(P_P)")
    right.set_title("fig. 3.7: minimising R_E instead of R_P")
    right.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
