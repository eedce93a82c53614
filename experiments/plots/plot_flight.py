#!/usr/bin/env python3
"""Plots of one simulated flight from its flight log (flightlog/flight_log.h, format
'riskplan-flight-log' version 1): the trajectory over the world's top view (boxes, cylinders,
street surfaces, goals, crash) and the altitude over time (the kinds of picture in the thesis's
fig. 6.5 and 6.6).

    plot_flight.py FLIGHT_LOG OUT_DIR      -> OUT_DIR/trajectory.png, OUT_DIR/altitude.png

The log describes itself: record types are declared by 'columns' lines and fields are looked up
by name, so this reads any 1.x log. A log cut short by a killed run is plotted up to its last
complete line.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402


def unescape(s):
    out, i = [], 0
    while i < len(s):
        if s[i] == "\\" and i + 1 < len(s):
            out.append({"t": "\t", "n": "\n"}.get(s[i + 1], s[i + 1]))
            i += 2
        else:
            out.append(s[i])
            i += 1
    return "".join(out)


def read_log(path):
    """Returns (header dict, {type: list of dict records}, truncated)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    truncated = not text.endswith("\n")
    lines = text.split("\n")[:-1]  # the last piece is empty, or a cut-off line
    if not lines or not lines[0].startswith("riskplan-flight-log\t"):
        sys.exit(f"{path}: not a riskplan flight log")
    header, columns, records = {}, {}, {}
    for line in lines[1:]:
        if not line or line.startswith("#"):
            continue
        f = line.split("\t")
        if f[0] == "header" and len(f) == 3:
            header[unescape(f[1])] = unescape(f[2])
        elif f[0] == "columns":
            columns[f[1]] = f[2:]
        elif f[0] in columns and len(f) == len(columns[f[0]]) + 1:
            records.setdefault(f[0], []).append(dict(zip(columns[f[0]], f[1:])))
    return header, records, truncated


def num(r, key):
    return float(r[key])


def box_corners(b):
    cx, cy, sx, sy, yaw = (num(b, k) for k in ("cx_m", "cy_m", "sx_m", "sy_m", "yaw_rad"))
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for lx, ly in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2)):
        pts.append((cx + c * lx - s * ly, cy + s * lx + c * ly))
    return pts


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    log_path, out_dir = sys.argv[1], sys.argv[2]
    header, rec, truncated = read_log(log_path)
    states = rec.get("state", [])
    t = [num(s, "time_s") for s in states]
    x = [num(s, "x_m") for s in states]
    y = [num(s, "y_m") for s in states]
    z = [num(s, "z_m") for s in states]
    title = (f"{header.get('world.name', '?')} — {header.get('option.mission.strategy', '?')}"
             f" / {header.get('option.planner.planner', '?')}, seed {header.get('seed', '?')}")
    if truncated or "end" not in rec:
        title += " (incomplete log)"

    # Top view.
    fig, ax = plt.subplots(figsize=(8, 8))
    for s in rec.get("surface", []):
        b = dict(s)
        ax.add_patch(Polygon(box_corners(b), closed=True, facecolor="#e8e8e8", edgecolor="none",
                             zorder=0))
    for b in rec.get("box", []):
        top = num(b, "cz_m") + num(b, "sz_m") / 2
        ax.add_patch(Polygon(box_corners(b), closed=True, facecolor="#9aa5b1",
                             edgecolor="#4a5561", alpha=0.55 + 0.4 * min(top, 20) / 20, zorder=1))
    for c in rec.get("cylinder", []):
        ax.add_patch(Circle((num(c, "base_x_m"), num(c, "base_y_m")), num(c, "radius_m"),
                            facecolor="#7fb27f", edgecolor="#3d6b3d", alpha=0.6, zorder=1))
    if states:
        sc = ax.scatter(x, y, c=z, s=2, cmap="viridis", zorder=3)
        fig.colorbar(sc, ax=ax, shrink=0.7, label="altitude (m)")
        ax.plot(x[0], y[0], marker="s", color="black", markersize=8, zorder=4, label="start")
    for g in rec.get("goal", []):
        gx, gy = num(g, "x_m"), num(g, "y_m")
        ax.plot(gx, gy, marker="*", color="#d62728", markersize=10, zorder=4)
        ax.annotate(g["goal"], (gx, gy), textcoords="offset points", xytext=(4, 4), fontsize=7)
    for c in rec.get("crash", []):
        ax.plot(num(c, "x_m"), num(c, "y_m"), marker="X", color="red", markersize=14, zorder=5,
                label=f"crash ({c['cause']})")
    bounds = [float(v) for v in header.get("world.bounds", "0 0 0 80 80 25").split()]
    ax.set_xlim(bounds[0], bounds[3])
    ax.set_ylim(bounds[1], bounds[4])
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "trajectory.png"), dpi=120)
    plt.close(fig)

    # Altitude over time, with the set-point and goal events.
    fig, ax = plt.subplots(figsize=(10, 4))
    if states:
        ax.plot(t, z, lw=1.2, label="altitude")
        ax.plot(t, [num(s, "sp_z_m") for s in states], lw=0.8, ls="--", alpha=0.7,
                label="set-point (carrot)")
    for e in rec.get("goal_event", []):
        colour = {"reached": "#2ca02c", "timed-out": "#ff7f0e"}.get(e["outcome"], "red")
        ax.axvline(num(e, "time_s"), color=colour, lw=0.6, alpha=0.7)
    for c in rec.get("crash", []):
        ax.axvline(num(c, "time_s"), color="red", lw=1.5, label="crash")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("altitude (m)")
    ax.set_ylim(bottom=0)
    ax.set_title(title + " — vertical lines: goals reached (green), timed out (orange)",
                 fontsize=9)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "altitude.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
