"""Shared by the flight plots (latency.py, visual.py): draw the world's boxes (the experiments'
obstacles.csv: label, centre, size, yaw) as footprints or side silhouettes."""
import math

from matplotlib.patches import Polygon, Rectangle


def first_run_boxes(rows):
    return [b for b in rows if b["run"] == rows[0]["run"]] if rows else []


def draw_footprints(ax, boxes):
    """Top view: each box's rotated footprint."""
    for b in boxes:
        cx, cy = float(b["cx_m"]), float(b["cy_m"])
        hx, hy = float(b["sx_m"]) / 2, float(b["sy_m"]) / 2
        c, s = math.cos(float(b["yaw_rad"])), math.sin(float(b["yaw_rad"]))
        corners = [(cx + c * x - s * y, cy + s * x + c * y)
                   for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
        ax.add_patch(Polygon(corners, closed=True, color="0.6", alpha=0.6, lw=0))


def draw_silhouettes(ax, boxes):
    """Side view along y: each box's extent in x (ignoring yaw) and its height."""
    for b in boxes:
        cx, cz = float(b["cx_m"]), float(b["cz_m"])
        sx, sz = float(b["sx_m"]), float(b["sz_m"])
        ax.add_patch(Rectangle((cx - sx / 2, cz - sz / 2), sx, sz, color="0.6", alpha=0.5, lw=0))
