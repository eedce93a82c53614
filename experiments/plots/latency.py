#!/usr/bin/env python3
"""Plots of `riskplan experiment latency` (and `riskplan demo`).

    python3 experiments/plots/latency.py --replans replans.csv --missions missions.csv --out P.png
        [--trajectory trajectory.csv --obstacles obstacles.csv --world-out T.png]

P.png: left, the empirical CDF of the replanning latency of every planner (log scale); right, box
plots of the expansions per replan. T.png (with --trajectory): the flown paths of every planner,
top view and altitude over time. Lines starting with '#' describe the run and are skipped.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from world_boxes import draw_footprints, first_run_boxes  # noqa: E402
from result_csv import read_rows  # noqa: E402


def planners_in(rows):
    names = []
    for r in rows:
        if r["planner"] not in names:
            names.append(r["planner"])
    return names


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--replans", required=True)
    parser.add_argument("--missions", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--trajectory")
    parser.add_argument("--obstacles")
    parser.add_argument("--world-out")
    args = parser.parse_args()
    replans = read_rows(args.replans)
    missions = read_rows(args.missions)
    names = planners_in(missions)

    fig, (cdf, box) = plt.subplots(1, 2, figsize=(13, 4.5))
    data = []
    for name in names:
        lat = sorted(max(1e-7, float(r["latency_s"]) * 1000.0) for r in replans
                     if r["planner"] == name)
        data.append([float(r["expansions"]) for r in replans if r["planner"] == name] or [0.0])
        if not lat:
            continue
        y = [(i + 1) / len(lat) for i in range(len(lat))]
        cdf.step(lat, y, where="post", label="%s (%d replans)" % (name, len(lat)))
    cdf.set_xscale("log")
    cdf.set_xlabel("replanning latency (ms, wall clock)")
    cdf.set_ylabel("fraction of replans")
    cdf.grid(alpha=0.3, which="both")
    cdf.legend(fontsize=8)
    box.boxplot(data, labels=names, showmeans=True)
    box.set_yscale("symlog", linthresh=10)
    box.set_ylabel("expansions per replan")
    box.tick_params(axis="x", labelrotation=20)
    box.grid(axis="y", alpha=0.3)
    fig.suptitle("replanning latency, %d mission(s) per planner" %
                 (len(missions) // max(1, len(names))))
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)

    if args.trajectory and args.world_out:
        traj = read_rows(args.trajectory)
        fig, (top, alt) = plt.subplots(1, 2, figsize=(13, 5))
        if args.obstacles:
            draw_footprints(top, first_run_boxes(read_rows(args.obstacles)))
        for name in names:
            pts = [r for r in traj if r["planner"] == name and r["run"] == traj[0]["run"]]
            top.plot([float(p["x_m"]) for p in pts], [float(p["y_m"]) for p in pts], label=name)
            alt.plot([float(p["time_s"]) for p in pts], [float(p["z_m"]) for p in pts],
                     label=name)
        top.set_aspect("equal")
        top.set_xlabel("x (m)")
        top.set_ylabel("y (m)")
        top.set_title("top view (first run)")
        alt.set_xlabel("simulated time (s)")
        alt.set_ylabel("altitude (m)")
        for ax in (top, alt):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.world_out, dpi=110)


if __name__ == "__main__":
    main()
