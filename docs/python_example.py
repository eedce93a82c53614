#!/usr/bin/python3
"""riskplan from Python: plan on a numpy grid, replan after the map changes, plot both paths.

    cmake --build build --target riskplan_python        # once (the module is built by default)
    PYTHONPATH=build/python /usr/bin/python3 docs/python_example.py [OUT.png]

A 60 x 40 grid (1 m cells) with two walls; the drone plans from the lower left to the upper right
with D* Lite, a wall grows across its path, and the planner repairs the path from where the
drone is by then. Writes the figure to OUT.png (default python_example.png).
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import riskplan

# Occupancy indexed [x, y]: 1 = occupied, 0 = free; a little uncertainty near the walls.
grid = np.zeros((60, 40))
grid[20, 0:28] = 1.0
grid[40, 12:40] = 1.0
grid[19, 0:28] = grid[21, 0:28] = 0.1
m = riskplan.Map.from_occupancy(grid, resolution=1.0)
start, goal = (2, 2), (57, 37)

# One static query: the path as (N, 3) cells and a summary with the cost breakdown.
cost = {"preset": "distance", "risk_weight": 20.0}  # lambda: cost of one expected failure
path, s = riskplan.plan(m, start, goal, planner="astar", cost=cost)
print(f"astar: {s.status}, cost {s.cost:.2f} = distance {s.breakdown['distance_cost']:.2f}"
      f" + risk {s.breakdown['risk_cost']:.2f}, {s.expansions} expansions")

# The same query with D* Lite, then a change of the map and a repair.
planner = riskplan.IncrementalPlanner(m, start, goal, planner="dstar-lite", cost=cost)
first, s1 = planner.replan()
drone = tuple(first[25][:2])  # the drone flew 25 cells
new_wall = [(30, y) for y in range(8, 40)]  # a wall appears between the two
changed = planner.update(new_wall, occupancy=1.0)
second, s2 = planner.replan(start=drone)
_, fresh = riskplan.plan(planner.map, drone, goal, planner="dijkstra", cost=cost)
assert s2.solved and abs(s2.cost - fresh.cost) < 1e-9 * fresh.cost
print(f"dstar-lite: first cost {s1.cost:.2f} ({s1.expansions} expansions); {changed} cells "
      f"changed; repaired cost {s2.cost:.2f} ({s2.expansions} expansions; a fresh search "
      f"gives {fresh.cost:.2f})")

fig, ax = plt.subplots(figsize=(7, 5))
ax.imshow(planner.map.occupancy[:, :, 0].T, origin="lower", cmap="Greys", vmin=0, vmax=1)
ax.plot(first[:, 0], first[:, 1], "-", color="tab:blue", label=f"first plan ({s1.cost:.1f})")
ax.plot(second[:, 0], second[:, 1], "-", color="tab:red", label=f"after the change ({s2.cost:.1f})")
ax.plot(*zip(*new_wall), "s", color="tab:orange", markersize=3, label="new wall")
ax.plot(*drone, "o", color="black", label="drone at replanning")
ax.set_xlabel("x (cells)")
ax.set_ylabel("y (cells)")
ax.legend(loc="lower right", fontsize=8)
out = sys.argv[1] if len(sys.argv) > 1 else "python_example.png"
fig.savefig(out, dpi=100, bbox_inches="tight")
print(f"wrote {out}")
