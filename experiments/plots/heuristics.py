#!/usr/bin/env python3
"""Thesis fig. 6.7-6.9 from `riskplan experiment heuristics` tables.

    python3 experiments/plots/heuristics.py --searches searches.csv --picture picture.csv \
        [--knees 10:alpha=4,40:alpha=8] --out curve.png --view-out expanded.png

curve.png, one row per map variant (known radius): (a) expansions / A* against alpha, (b) cost /
optimal against alpha, (c) the two merged (fig. 6.9): one point per alpha, the risk heuristic as
the red point, the summary's knee circled. expanded.png: top view of the vertices expanded on the
first pictured run (fig. 6.7), one row per map variant and one panel per recorded configuration:
expanded columns shaded by count, obstacles (top altitude) in grey, the path in magenta.
Lines starting with '#' describe the run and are skipped.
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from result_csv import read_rows  # noqa: E402


def curve(rows):
    order, points = [], {}
    for r in rows:
        if r["status"] != "solved":
            continue
        name = r["config"]
        if name not in points:
            order.append(name)
            points[name] = {"alpha": float(r["alpha"]), "risk": r["risk_heuristic"] == "1",
                            "e": [], "c": []}
        points[name]["e"].append(float(r["expansion_ratio"]))
        points[name]["c"].append(float(r["cost_ratio"]))
    out = []
    for name in order:
        p = points[name]
        e = math.exp(float(np.mean(np.log(np.maximum(p["e"], 1e-12)))))
        out.append((name, p["alpha"], p["risk"], e, float(np.mean(p["c"]))))
    return out


def draw_curve(rows, knees, path):
    radii = []
    for r in rows:
        if r["known_radius_m"] not in radii:
            radii.append(r["known_radius_m"])
    fig, grid = plt.subplots(max(1, len(radii)), 3, figsize=(14, 4.2 * max(1, len(radii))),
                             squeeze=False)
    for axes, radius in zip(grid, radii):
        draw_variant(axes, [r for r in rows if r["known_radius_m"] == radius],
                     knees.get(float(radius), ""), float(radius))
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def draw_variant(axes, rows, knee, radius):
    pts = curve(rows)
    alpha = [p for p in pts if not p[2]]
    risk = [p for p in pts if p[2]]
    variant = "everything known" if radius < 0 else f"known within {radius:g} m"
    a = [p[1] for p in alpha]
    axes[0].plot(a, [p[3] for p in alpha], marker="o")
    axes[0].set_xscale("log", base=2)
    axes[0].set_xlabel("overestimation factor alpha")
    axes[0].set_ylabel("expansions / exact A* (geometric mean)")
    axes[0].set_title(f"fig. 6.8a ({variant})")
    axes[1].plot(a, [p[4] for p in alpha], marker="o", color="tab:orange")
    axes[1].set_xscale("log", base=2)
    axes[1].set_xlabel("overestimation factor alpha")
    axes[1].set_ylabel("solution cost / optimal (mean)")
    axes[1].set_title(f"fig. 6.8b ({variant})")
    ax = axes[2]
    ax.plot([p[3] for p in alpha], [p[4] for p in alpha], marker="o", color="tab:blue",
            label="alpha sweep")
    for p in alpha:
        ax.annotate(f"{p[1]:g}", (p[3], p[4]), textcoords="offset points", xytext=(4, 4),
                    fontsize=7)
        if p[0] == knee:
            ax.scatter([p[3]], [p[4]], s=160, facecolors="none", edgecolors="black",
                       label=f"knee ({p[0]})")
    for p in risk:
        ax.scatter([p[3]], [p[4]], color="red", zorder=5, label="risk heuristic, alpha 1")
    ax.set_xscale("log")
    ax.set_xlabel("expansions / exact A*")
    ax.set_ylabel("cost / optimal")
    ax.set_title(f"fig. 6.9: both merged ({variant})")
    ax.legend(fontsize=8)


def draw_view(rows, path, title="fig. 6.7: expanded vertices, top view", by_variant=True):
    if not rows:
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.text(0.5, 0.5, "no pictured run", ha="center")
        fig.savefig(path, dpi=100)
        return
    run = rows[0]["run"]
    rows = [r for r in rows if r["run"] == run]
    obstacles = [r for r in rows if r["kind"] == "obstacle"]
    configs = []
    for r in rows:
        if r["kind"] == "expanded" and r["config"] not in configs:
            configs.append(r["config"])
    # Configurations are "<variant> <name>", e.g. "r10 alpha=4": one row per variant.
    def variant_of(c):
        return c.split(" ")[0] if by_variant else ""

    variants = []
    for c in configs:
        if variant_of(c) not in variants:
            variants.append(variant_of(c))
    cols = max(1, max((sum(1 for c in configs if variant_of(c) == v) for v in variants),
                      default=1))
    fig, axes = plt.subplots(max(1, len(variants)), cols,
                             figsize=(5.2 * cols, 5 * max(1, len(variants))), squeeze=False)
    placed = []
    for row, v in enumerate(variants):
        for col, c in enumerate([c for c in configs if variant_of(c) == v]):
            placed.append((axes[row][col], c))
    for ax, config in placed:
        if obstacles:
            ax.scatter([float(r["x_m"]) for r in obstacles], [float(r["y_m"]) for r in obstacles],
                       c=[float(r["z_m"]) for r in obstacles], cmap="Greys", vmin=0, marker="s",
                       s=6, linewidths=0)
        exp = [r for r in rows if r["config"] == config and r["kind"] == "expanded"]
        sc = ax.scatter([float(r["x_m"]) for r in exp], [float(r["y_m"]) for r in exp],
                        c=[float(r["count"]) for r in exp], cmap="viridis", marker="s", s=6,
                        linewidths=0)
        fig.colorbar(sc, ax=ax, label="expanded vertices in the column")
        pth = sorted((r for r in rows if r["config"] == config and r["kind"] == "path"),
                     key=lambda r: int(r["count"]))
        ax.plot([float(r["x_m"]) for r in pth], [float(r["y_m"]) for r in pth], color="magenta",
                lw=1.5)
        if pth:
            ax.scatter([float(pth[0]["x_m"])], [float(pth[0]["y_m"])], color="red", zorder=5)
        ax.set_aspect("equal")
        ax.set_title(f"{config}: {len(exp)} columns, "
                     f"{int(sum(float(r['count']) for r in exp))} expansions", fontsize=9)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    fig.suptitle(f"{title} (run {run})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--searches", required=True)
    parser.add_argument("--picture", required=True)
    parser.add_argument("--knees", default="")
    parser.add_argument("--out", required=True)
    parser.add_argument("--view-out", required=True)
    args = parser.parse_args()
    knees = {}
    for item in filter(None, args.knees.split(",")):
        radius, name = item.split(":", 1)
        knees[float(radius)] = name
    draw_curve(read_rows(args.searches), knees, args.out)
    draw_view(read_rows(args.picture), args.view_out)


if __name__ == "__main__":
    main()
