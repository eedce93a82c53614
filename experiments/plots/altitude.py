#!/usr/bin/env python3
"""Thesis fig. 6.3 from `riskplan experiment altitude` tables.

    python3 experiments/plots/altitude.py --altitude altitude.csv --profile profile.csv --out P.png

Left: cruise (highest) and mean altitude of the optimal path against the distance to the goal.
Right: the height profiles of a few of the paths (altitude against distance flown).
Lines starting with '#' describe the run and are skipped.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from result_csv import read_rows  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--altitude", required=True)
    parser.add_argument("--profile", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    rows = [r for r in read_rows(args.altitude) if r["status"] == "solved"]
    rows.sort(key=lambda r: float(r["distance_m"]))
    profile = read_rows(args.profile)

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    d = [float(r["distance_m"]) for r in rows]
    left.step(d, [float(r["cruise_altitude_m"]) for r in rows], where="mid", marker="o", ms=3,
              label="cruise (highest) altitude")
    left.plot(d, [float(r["mean_altitude_m"]) for r in rows], marker=".", ls="--",
              label="mean altitude of horizontal moves")
    left.set_xlabel("distance to the goal (m)")
    left.set_ylabel("altitude (m, cell centre)")
    left.set_title("fig. 6.3: flying altitude by distance to goal")
    left.legend(loc="lower right", fontsize=8)

    runs = [r["run"] for r in rows]
    if runs:
        picks = sorted({runs[int(round(k * (len(runs) - 1) / 4))] for k in range(5)}, key=int)
        for run in picks:
            pts = [p for p in profile if p["run"] == run]
            pts.sort(key=lambda p: int(p["step"]))
            dist = next(float(r["distance_m"]) for r in rows if r["run"] == run)
            right.plot([float(p["x_m"]) for p in pts], [float(p["z_m"]) for p in pts],
                       label=f"{dist:g} m")
    right.set_xlabel("x along the path (m)")
    right.set_ylabel("altitude (m)")
    right.set_title("height profiles of the optimal paths")
    right.legend(loc="upper right", fontsize=8, title="distance")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
