#!/usr/bin/env python3
"""Top and side view of an occupancy map, from the CSVs `riskplan map render` writes.

    python3 experiments/plots/render_map.py --top P.top.csv --side P.side.csv \
        [--shapes P.shapes.csv] [--title T] --out view.png

P.top.csv   x_m,y_m,top_m,known_fraction   per map column: altitude of the top of the highest
                                            occupied cell (nan: none) and the known fraction
P.side.csv  x_m,z_m,occupied_fraction,known_fraction   per (x, z): fractions along y
P.shapes.csv (worlds) kind,label,cx_m,cy_m,cz_m,sx_m,sy_m,sz_m,yaw_rad   boxes, cylinders and
            ground surfaces, outlined on the top view
Lines starting with '#' describe the run and are skipped. Unknown space is drawn hatched grey.
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from result_csv import read_rows  # noqa: E402


def to_grid(rows, xkey, ykey, value):
    """Rows on a regular grid -> (2-D array [y, x], extent)."""
    xs = sorted({float(r[xkey]) for r in rows})
    ys = sorted({float(r[ykey]) for r in rows})
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: i for i, y in enumerate(ys)}
    grid = np.full((len(ys), len(xs)), np.nan)
    for r in rows:
        grid[iy[float(r[ykey])], ix[float(r[xkey])]] = float(r[value])
    dx = xs[1] - xs[0] if len(xs) > 1 else 1.0
    dy = ys[1] - ys[0] if len(ys) > 1 else 1.0
    extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
    return grid, extent


def draw_unknown(ax, known, extent):
    mask = np.where(known <= 0.0, 1.0, np.nan)
    ax.imshow(mask, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=4,
              interpolation="nearest", alpha=0.6)


def draw_shapes(ax, shapes):
    for s in shapes:
        cx, cy = float(s["cx_m"]), float(s["cy_m"])
        sx, sy, yaw = float(s["sx_m"]), float(s["sy_m"]), float(s["yaw_rad"])
        if s["kind"] == "cylinder":
            ax.add_patch(patches.Circle((cx, cy), sx / 2, fill=False, lw=0.6, ec="black"))
            continue
        c, n = math.cos(yaw), math.sin(yaw)
        corner = (cx - (c * sx - n * sy) / 2, cy - (n * sx + c * sy) / 2)
        if s["kind"] == "surface":
            ax.add_patch(patches.Rectangle(corner, sx, sy, angle=math.degrees(yaw), fill=True,
                                           fc="none", ec="dimgray", lw=0.8, ls="--", zorder=0))
        else:
            ax.add_patch(patches.Rectangle(corner, sx, sy, angle=math.degrees(yaw), fill=False,
                                           ec="black", lw=0.6))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--top", required=True)
    p.add_argument("--side", required=True)
    p.add_argument("--shapes")
    p.add_argument("--title", default="map")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv[1:])

    top_rows, side_rows = read_rows(a.top), read_rows(a.side)
    if not top_rows or not side_rows:
        sys.stderr.write("render_map.py: empty input\n")
        return 2
    top, top_extent = to_grid(top_rows, "x_m", "y_m", "top_m")
    top_known, _ = to_grid(top_rows, "x_m", "y_m", "known_fraction")
    side, side_extent = to_grid(side_rows, "x_m", "z_m", "occupied_fraction")
    side_known, _ = to_grid(side_rows, "x_m", "z_m", "known_fraction")

    width = top_extent[1] - top_extent[0]
    depth = top_extent[3] - top_extent[2]
    height = side_extent[3] - side_extent[2]
    fig, (ax_top, ax_side) = plt.subplots(
        2, 1, figsize=(8, 8 * (depth + height) / width + 1.5),
        gridspec_kw={"height_ratios": [depth, max(height, 0.15 * depth)]})

    im = ax_top.imshow(top, origin="lower", extent=top_extent, cmap="viridis",
                       interpolation="nearest", vmin=0.0)
    draw_unknown(ax_top, top_known, top_extent)
    if a.shapes:
        draw_shapes(ax_top, read_rows(a.shapes))
    ax_top.set_title(a.title + ": top view")
    ax_top.set_xlabel("x (m, east)")
    ax_top.set_ylabel("y (m, north)")
    ax_top.set_aspect("equal")
    fig.colorbar(im, ax=ax_top, label="top of highest occupied cell (m)", shrink=0.8)

    side_plot = np.where(side_known > 0.0, side, np.nan)
    im2 = ax_side.imshow(side_plot, origin="lower", extent=side_extent, cmap="magma_r",
                         interpolation="nearest", vmin=0.0, vmax=max(0.05, np.nanmax(side_plot)))
    draw_unknown(ax_side, side_known, side_extent)
    ax_side.set_title("side view (looking north): fraction of cells along y that are occupied")
    ax_side.set_xlabel("x (m)")
    ax_side.set_ylabel("z (m)")
    ax_side.set_aspect("equal")
    fig.colorbar(im2, ax=ax_side, label="occupied fraction", shrink=0.8)

    fig.tight_layout()
    fig.savefig(a.out, dpi=120, format="png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
