#!/usr/bin/python3
"""What a call of riskplan.plan costs beyond the C++ search it runs, on one map.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/call_overhead.py [MAP] [--repeats N]

For each query of the map's MovingAI scenario file (or a fixed query), it times the Python call
(time.perf_counter around riskplan.plan) and reads the C++ search's own time from the summary
(SearchSummary::time_in_seconds, measured inside Planner::Solve). Their difference is the call's
overhead: argument conversion, building the risk map from the grid (linear in its cells), the
planner's graph, and the summary's conversion to Python objects. Prints medians per planner.
"""
import argparse
import pathlib
import statistics
import time

import riskplan

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map", nargs="?", default=str(ROOT / "tests/data/movingai/2d/arena.map"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--queries", type=int, default=40)
    args = ap.parse_args()
    m = riskplan.Map.load(args.map)
    scen = pathlib.Path(args.map + ".scen")
    queries = []
    for line in scen.read_text().splitlines()[1:]:
        p = line.split()
        queries.append(((int(p[4]), int(p[5])), (int(p[6]), int(p[7]))))
    queries = queries[-args.queries:]  # the longest ones (scenarios are sorted by length)
    print(f"{m}: {len(queries)} queries x {args.repeats} repeats")
    print(f"{'planner':>14} {'python call':>12} {'C++ search':>11} {'overhead':>10}  (medians, us)")
    for planner in ("astar", "dijkstra", "staged"):
        call, search = [], []
        for _ in range(args.repeats):
            for start, goal in queries:
                t0 = time.perf_counter()
                _, s = riskplan.plan(m, start, goal, planner=planner)
                call.append(time.perf_counter() - t0)
                search.append(s.time_in_seconds)
        c, s = statistics.median(call) * 1e6, statistics.median(search) * 1e6
        over = statistics.median(a - b for a, b in zip(call, search)) * 1e6
        print(f"{planner:>14} {c:12.1f} {s:11.1f} {over:10.1f}")


if __name__ == "__main__":
    main()
