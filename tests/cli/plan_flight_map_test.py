#!/usr/bin/python3
"""`riskplan plan` on a flight's OctoMap: a short `riskplan fly` writes map.bt and flight.log; then
plan runs on map.bt from the flight's start to the goal it reached, in metres, and writes the
path's cells and waypoints. Checked against the flight log and against geometry: the path starts
and ends in the cells of those points, moves between adjacent cells, stays under the risk
ceiling, its reported length is the sum of its steps, and the waypoints are the path's turning
points in order.

    plan_flight_map_test.py RISKPLAN_BINARY WORK_DIR
"""
import csv
import math
import pathlib
import re
import shutil
import subprocess
import sys

cli, work = sys.argv[1], pathlib.Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)


def run(*args, expect=0):
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=600)
    print(f"riskplan {' '.join(map(str, args))}\n{r.stdout}{r.stderr}")
    if r.returncode != expect:
        sys.exit(f"FAILED: exit status {r.returncode}, expected {expect}")
    return r.stdout + r.stderr


def check(ok, what):
    if not ok:
        sys.exit(f"FAILED: {what}")


def table(path):
    with open(path) as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


flight = work / "flight"
run("fly", "--world", "two-houses", "--goals", "1", "--seed", "1", "--camera-width", "32",
    "--camera-height", "24", "--no-plots", "--no-progress", "--out", flight)

# The flight's start (first state record) and the goal it reached (goal_event -> goal).
columns, rows = {}, {}
for line in (flight / "flight.log").read_text().splitlines():
    f = line.split("\t")
    if f[0] == "columns":
        columns[f[1]] = f[2:]
    elif f[0] in columns:
        rows.setdefault(f[0], []).append(dict(zip(columns[f[0]], f[1:])))
start = [float(rows["state"][0][k]) for k in ("x_m", "y_m", "z_m")]
reached = [e["goal"] for e in rows["goal_event"] if e["outcome"] == "reached"]
check(reached, "the flight reached no goal")
goal_row = next(g for g in rows["goal"] if g["goal"] == reached[0])
goal = [float(goal_row[k]) for k in ("x_m", "y_m", "z_m")]

fmt = lambda p: ",".join(repr(v) for v in p)
path_csv, waypoints_csv = work / "path.csv", work / "waypoints.csv"
out = run("plan", "--map", flight / "map.bt", "--start-m", fmt(start), "--goal-m", fmt(goal),
          "--cell-size", "1", "--out", path_csv, "--waypoints", waypoints_csv)
check("(octomap .bt, 1 m voxels" in out, "the map was not read as an OctoMap")
m = re.search(r"horizontal ([0-9.e+-]+) m, up ([0-9.e+-]+) m, down ([0-9.e+-]+) m", out)
check(m, "no cost breakdown in the report")
reported_length = sum(float(x) for x in m.groups())

cells = table(path_csv)
check(len(cells) >= 2, "the path has fewer than 2 cells")
centre = lambda r: [float(r["center_x_m"]), float(r["center_y_m"]), float(r["center_z_m"])]
# 1 m cells on OctoMap's key grid: cell k spans [k, k + 1) m, its centre is k + 0.5.
for point, row, what in ((start, cells[0], "start"), (goal, cells[-1], "goal")):
    want = [math.floor(v) + 0.5 for v in point]
    check(centre(row) == want, f"the path's {what} cell centre {centre(row)}, expected {want}")
length = 0.0
for a, b in zip(cells, cells[1:]):
    d = [int(b[k]) - int(a[k]) for k in "xyz"]
    check(max(map(abs, d)) == 1, f"step {a['step']} -> {b['step']} is not to an adjacent cell")
    length += math.sqrt(sum(x * x for x in d))
check(all(float(r["risk"]) <= 0.5 for r in cells), "a path cell is above the risk ceiling 0.5")
check(abs(length - reported_length) < 1e-3 * max(1.0, length),
      f"steps add up to {length} m, the report says {reported_length} m")

points = [[float(r[k]) for k in ("x_m", "y_m", "z_m")] for r in table(waypoints_csv)]
centres = [centre(r) for r in cells]
check(points[0] == centres[0] and points[-1] == centres[-1], "waypoints miss an end of the path")
turns = [centres[0]] + [c for p, c, n in zip(centres, centres[1:], centres[2:])
                        if [x - y for x, y in zip(c, p)] != [x - y for x, y in zip(n, c)]]
turns.append(centres[-1])
check(points == turns, f"waypoints {points} are not the path's turning points {turns}")

# A cell size that is no multiple of the tree's resolution is refused, and nothing is written.
bad = work / "bad.csv"
err = run("plan", "--map", flight / "map.bt", "--start-m", fmt(start), "--goal-m", fmt(goal),
          "--cell-size", "1.5", "--out", bad, expect=2)
check("--cell-size: cell_size_in_meters = 1.5 is not an integer multiple" in err, "message")
check(not bad.exists(), "a refused run wrote its output")
print(f"OK: {len(cells)} cells, {len(points)} waypoints, {length:.3f} m")
