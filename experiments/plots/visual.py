#!/usr/bin/env python3
"""Thesis fig. 6.5 and 6.6 from `riskplan experiment visual` tables.

    python3 experiments/plots/visual.py --trajectory trajectory.csv --obstacles obstacles.csv \
        --top TOP.png --profile PROFILE.png

TOP.png: the flown paths of risk, prior and smooth over the two houses (top view) with the
street's middle (y = 21). PROFILE.png: altitude against x with the houses' silhouettes. The first
run's flights are drawn solid, the others faint.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from world_boxes import draw_footprints, draw_silhouettes, first_run_boxes  # noqa
from result_csv import read_rows  # noqa: E402

COLOURS = {"risk": "tab:red", "prior": "tab:blue", "smooth": "tab:green"}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--trajectory", required=True)
    parser.add_argument("--obstacles", required=True)
    parser.add_argument("--top", required=True)
    parser.add_argument("--profile", required=True)
    args = parser.parse_args()
    traj = read_rows(args.trajectory)
    boxes = first_run_boxes(read_rows(args.obstacles))
    runs = sorted({r["run"] for r in traj}, key=int)

    top, ax_top = plt.subplots(figsize=(10, 5))
    side, ax_side = plt.subplots(figsize=(10, 4))
    draw_footprints(ax_top, boxes)
    draw_silhouettes(ax_side, boxes)
    ax_top.axhline(21, color="0.4", ls=":", lw=1, label="street middle (y = 21)")
    for strategy, colour in COLOURS.items():
        for i, run in enumerate(runs):
            pts = [r for r in traj if r["strategy"] == strategy and r["run"] == run]
            if not pts:
                continue
            x = [float(p["x_m"]) for p in pts]
            label = strategy if i == 0 else None
            alpha = 1.0 if i == 0 else 0.3
            ax_top.plot(x, [float(p["y_m"]) for p in pts], color=colour, alpha=alpha,
                        label=label)
            ax_side.plot(x, [float(p["z_m"]) for p in pts], color=colour, alpha=alpha,
                         label=label)
    ax_top.set_aspect("equal")
    ax_top.set_xlabel("x (m)")
    ax_top.set_ylabel("y (m)")
    ax_top.set_title("two houses: top view")
    ax_side.set_xlabel("x (m)")
    ax_side.set_ylabel("altitude (m)")
    ax_side.set_title("height profile (houses drawn by their x-extent)")
    for ax in (ax_top, ax_side):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    top.tight_layout()
    top.savefig(args.top, dpi=110)
    side.tight_layout()
    side.savefig(args.profile, dpi=110)


if __name__ == "__main__":
    main()
