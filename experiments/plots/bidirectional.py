#!/usr/bin/env python3
"""Thesis fig. 6.10 and 6.11 from `riskplan experiment bidirectional` tables.

    python3 experiments/plots/bidirectional.py --searches searches.csv --picture picture.csv \
        --out ratio.png --view-out expanded.png

ratio.png: per alpha, the distribution of the expansion ratio bidirectional / one-way over the
random wall placements (log scale), with the thesis's factor 2 marked.
expanded.png: top view of the first pictured run, one-way (fig. 6.10) and bidirectional
(fig. 6.11): expanded columns shaded by count, the wall in grey, the path in magenta.
Lines starting with '#' describe the run and are skipped.
"""
import argparse
import importlib.util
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
        key = (float(r["alpha"]), r["run"])
        pairs.setdefault(key, {})[r["search"]] = max(1.0, float(r["expansions"]))
    by_alpha = {}
    for (alpha, _), p in pairs.items():
        if "one-way" in p and "bidirectional" in p:
            by_alpha.setdefault(alpha, []).append(p["bidirectional"] / p["one-way"])
    alphas = sorted(by_alpha)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    if alphas:
        ax.boxplot([by_alpha[a] for a in alphas], labels=[f"{a:g}" for a in alphas])
    ax.axhline(2.0, color="red", ls="--", lw=0.8, label="thesis: about 2x")
    ax.axhline(1.0, color="black", lw=0.6)
    ax.set_yscale("log")
    ax.set_xlabel("overestimation factor alpha")
    ax.set_ylabel("expansions bidirectional / one-way")
    ax.set_title("wall between start and goal: random placements")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)

    # The top view is drawn like the heuristics experiment's (same picture table format).
    spec = importlib.util.spec_from_file_location(
        "heuristics_plot", os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                        "heuristics.py"))
    heuristics = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(heuristics)
    heuristics.draw_view(read_rows(args.picture), args.view_out,
                         title="fig. 6.10 / 6.11: one-way vs bidirectional, expanded vertices")


if __name__ == "__main__":
    main()
