#!/usr/bin/env python3
"""Thesis fig. 6.10 and 6.11 from `riskplan experiment bidirectional` tables.

    python3 experiments/plots/bidirectional.py --searches searches.csv --picture picture.csv \
        --out ratio.png --view-out expanded.png

ratio.png: per alpha, the geometric mean over the placements of the ratios bidirectional /
one-way of expansions (left) and of search time (right) against the wall length (0: the no-wall
control), with the thesis's factor 2 marked.
expanded.png: top view of the first pictured run with the longest wall, one-way (fig. 6.10) and
bidirectional (fig. 6.11): expanded columns shaded by count, the wall in grey, the path in
magenta.
Lines starting with '#' describe the run and are skipped.
"""
import argparse
import importlib.util
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from result_csv import read_rows  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--searches", required=True)
    parser.add_argument("--picture", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--view-out", required=True)
    args = parser.parse_args()
    rows = read_rows(args.searches)
    pairs = {}
    for r in rows:
        if r["status"] != "solved":
            continue
        key = (float(r["alpha"]), float(r["wall_length_m"]), r["run"])
        pairs.setdefault(key, {})[r["search"]] = (max(1.0, float(r["expansions"])),
                                                  max(1e-7, float(r["seconds"])))
    ratios = {}
    for (alpha, length, _), p in pairs.items():
        if "one-way" in p and "bidirectional" in p:
            e = p["bidirectional"][0] / p["one-way"][0]
            t = p["bidirectional"][1] / p["one-way"][1]
            ratios.setdefault(alpha, {}).setdefault(length, []).append((e, t))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for alpha in sorted(ratios):
        lengths = sorted(ratios[alpha])
        for k, ax in enumerate(axes):
            means = [math.exp(sum(math.log(v[k]) for v in ratios[alpha][length]) /
                              len(ratios[alpha][length])) for length in lengths]
            ax.plot(lengths, means, marker="o", label=f"alpha {alpha:g}")
    for ax, what in zip(axes, ("expansions", "search time")):
        ax.axhline(2.0, color="red", ls="--", lw=0.8, label="thesis: about 2x")
        ax.axhline(1.0, color="black", lw=0.6)
        ax.set_yscale("log")
        ax.set_xlabel("wall length (m; 0: no wall)")
        ax.set_ylabel(f"{what} bidirectional / one-way (geometric mean)")
        ax.legend(fontsize=8)
    axes[0].set_title("fig. 6.10/6.11: expansions")
    axes[1].set_title("fig. 6.10/6.11: time")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)

    # The top view is drawn like the heuristics experiment's (same picture table format).
    spec = importlib.util.spec_from_file_location(
        "heuristics_plot", os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                        "heuristics.py"))
    heuristics = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(heuristics)
    heuristics.draw_view(read_rows(args.picture), args.view_out,
                         title="fig. 6.10 / 6.11: one-way vs bidirectional, expanded vertices",
                         by_variant=False)


if __name__ == "__main__":
    main()
