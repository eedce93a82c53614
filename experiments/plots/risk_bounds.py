#!/usr/bin/env python3
"""Thesis fig. 3.6 and 3.7 from `riskplan experiment risk-bounds` tables.

    python3 experiments/plots/risk_bounds.py --paths paths.csv --grids grids.csv \
        [--bins-per-decade 10] [--crossing R_E] --out P.png

Left: the bounds 1 - exp(-R_E) <= R_P <= R_E (eq. 3.26) against R_E, with the sampled random
paths. Right (fig. 3.7): the mean over random grids of R_P(path minimising R_E) - R_P(path
minimising R_P) against the R_E of the path minimising R_E, risk objective, one curve per grid
size, in the summary's log bins (centred on powers of 10^(1/bins-per-decade)) with 95 % intervals
(normal approximation); the 1e-6 level, R_E = 0.1 and the 3x3 curve's crossing of 1e-6 marked.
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
    parser.add_argument("--bins-per-decade", type=int, default=10)
    parser.add_argument("--crossing", default="")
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

    per = args.bins_per_decade
    colours = {2: "tab:blue", 3: "tab:green", 4: "tab:orange", 5: "tab:purple"}
    sizes = sorted({int(float(r["grid_size"])) for r in grids if r["objective"] == "risk"})
    for size in sizes:
        by_bin = {}
        for r in grids:
            if r["objective"] != "risk" or int(float(r["grid_size"])) != size:
                continue
            chosen = float(r["expected_path_re"])
            if not chosen > 0.0:
                continue
            k = int(math.floor(math.log10(chosen) * per + 0.5))
            by_bin.setdefault(k, []).append(float(r["probability_difference"]))
        centres, means, lows, highs = [], [], [], []
        for k in sorted(by_bin):
            d = np.array(by_bin[k])
            m = float(d.mean())
            half = 1.96 * float(d.std(ddof=1)) / math.sqrt(len(d)) if len(d) > 1 else 0.0
            centres.append(10.0 ** (k / per))
            means.append(m)
            lows.append(m - half)
            highs.append(m + half)
        colour = colours.get(size, "grey")
        right.plot(centres, means, marker="o", ms=3, color=colour, label=f"{size}x{size} grids")
        right.fill_between(centres, lows, highs, color=colour, alpha=0.15)
    right.axvline(0.1, color="black", lw=0.6, ls=":", label="R_E = 0.1 (thesis)")
    if args.crossing and math.isfinite(float(args.crossing)):
        right.axvline(float(args.crossing), color="tab:red", lw=0.8, ls="--",
                      label=f"3x3 crosses 1e-6 at R_E = {float(args.crossing):.3g}")
    right.axhline(1e-6, color="black", lw=0.6, ls="-.", label="1e-6 (thesis)")
    right.set_xscale("log")
    right.set_yscale("symlog", linthresh=1e-9)
    right.set_xlabel("R_E of the path minimising R_E")
    right.set_ylabel("mean R_P(P_E) - R_P(P_P)")
    right.set_title("fig. 3.7: minimising R_E instead of R_P (risk objective)")
    right.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
