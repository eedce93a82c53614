#!/usr/bin/env python3
"""Why the held-out missions of `riskplan experiment calibration` crashed or timed out.

The experiment keeps no flight logs (missions.csv, goals.csv and traversals.csv only). Every
mission depends only on its seed and its flown parameters, both in missions.csv, so `replay`
flies the crashed (and, with --timeouts SIDE, the timed-out) missions again with `riskplan fly`
and the same options, keeps their flight logs, and checks that each replay repeats the recorded
flight (simulated time, crash, goals reached). `report` reads the run folders and those logs and
prints the crash causes and the time-out causes per side.

    scripts/calibration_causes.py replay --riskplan build/bin/riskplan --logs LOGS \
        --timeouts mis-set RUN_DIR...
    scripts/calibration_causes.py report --logs LOGS RUN_DIR...

Crash classes (the simulator's attribution, sim/crash_attribution.h, refined by the crash record):
  blind              no cell of the solid within reach was an obstacle in the map before the
                     crash (`unobserved`): the planner could not have known it;
  deviation-ground   the vehicle was off the planned path by more than the corridor tolerance
                     (`follower`; at gusts 6 m/s the gusts push it off) and hit the ground;
  deviation-solid    the same, into a solid (house, office, tree, ...);
  accepted-risk      the solid was observed and the path legal, the vehicle on it: a cell the
                     model priced under the ceiling;
  illegal-path       the path entered, when planned, a cell above the ceiling (`planner`).
Flags: goal-near-solid (the crash within 3 m of the leg's goal, and that goal within 2 m of a
solid).

Time-out classes (per timed-out goal, first that applies):
  goal-in-clearance  a plan of the leg replaced its goal cell (goal_repaired: the goal cell was
                     illegal, e.g. inside the clearance of an observed wall) and the vehicle
                     came within 2 m of the goal;
  goal-unreachable   the leg's last plan failed (no path at the ceiling, or budget-exhausted);
  start-in-clearance the leg's plans started from a repaired start cell most of the time;
  no-progress        plans solved to the end, but the vehicle never came within 2 m: it flew
                     back and forth (distance flown vs straight distance in the table).

Standard library only.
"""

import argparse
import csv
import hashlib
import math
import os
import subprocess
import sys

SIDE_NAMES = {"default": "defaults", "mis-set": "mis-set", "fitted": "calibrated"}


def fail(message):
    sys.stderr.write("calibration_causes.py: " + message + "\n")
    sys.exit(2)


def read_table(path):
    """Rows (dicts) and '# parameter.x v' header values of an experiment CSV."""
    if not os.path.isfile(path):
        fail("missing file '%s'" % path)
    params = {}
    lines = []
    with open(path, newline="") as f:
        for line in f:
            if line.startswith("#"):
                parts = line[1:].strip().split(" ", 1)
                if parts[0].startswith("parameter.") and len(parts) == 2:
                    params[parts[0][len("parameter."):]] = parts[1]
                continue
            lines.append(line)
    rows = list(csv.DictReader(lines))
    return rows, params


def load_run(folder, phase="evaluate"):
    missions, params = read_table(os.path.join(folder, "missions.csv"))
    goals, _ = read_table(os.path.join(folder, "goals.csv"))
    for needed in ("strategy", "goals", "gusts", "cruise-speed", "goal-timeout", "crash-cost",
                   "world", "clearance"):
        if needed not in params:
            fail("'%s/missions.csv' has no '# parameter.%s' line" % (folder, needed))
    missions = [m for m in missions if phase == "any" or m.get("phase") == phase]
    return {"folder": folder, "name": os.path.basename(os.path.normpath(folder)),
            "params": params, "missions": missions, "goals": goals}


def flown_key(row):
    """A log folder name per flown mission: side, seed and a digest of its parameters."""
    text = "|".join([row["neighbour_risk"], row["height_prior"], row["risk_scale"],
                     row["lambda"]])
    digest = hashlib.sha1(text.encode()).hexdigest()[:8]
    return "%s-%s-%s" % (row["params"], row["mission_seed"], digest)


def risk_yaml(row, clearance):
    prior = row["height_prior"]
    if prior.startswith("none"):
        fail("strategy 'risk' missions cannot be replayed from missions.csv (prior averaged)")
    edges, probs = [], []
    for item in prior.split():
        a, b = item.split(":")
        edges.append(a)
        probs.append(b)
    return ("neighbour_risk: %s\nrisk_scale: %s\nobstacle_clearance: %s\nheight_prior:\n"
            "  min_altitude_in_meters: [%s]\n  probability: [%s]\n" %
            (row["neighbour_risk"], row["risk_scale"], clearance, ", ".join(edges),
             ", ".join(probs)))


def parse_log(path):
    """The records of a flight log that the report needs."""
    cols = {}
    out = {"solids": [], "goals": {}, "plans": [], "cells": [], "states": [], "events": [],
           "crash": None, "end": None}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            fields = line.rstrip("\n").split("\t")
            kind = fields[0]
            if kind == "columns":
                cols[fields[1]] = fields[2:]
                continue
            if kind not in cols:
                continue
            rec = dict(zip(cols[kind], fields[1:]))
            if kind == "box":
                out["solids"].append(("box", rec["label"], float(rec["cx_m"]), float(rec["cy_m"]),
                                      float(rec["cz_m"]), float(rec["sx_m"]), float(rec["sy_m"]),
                                      float(rec["sz_m"]), float(rec["yaw_rad"])))
            elif kind == "cylinder":
                out["solids"].append(("cylinder", rec["label"], float(rec["base_x_m"]),
                                      float(rec["base_y_m"]), float(rec["base_z_m"]),
                                      float(rec["radius_m"]), float(rec["height_m"])))
            elif kind == "goal":
                out["goals"][int(rec["goal"])] = (float(rec["x_m"]), float(rec["y_m"]),
                                                  float(rec["z_m"]))
            elif kind == "plan":
                out["plans"].append(rec)
            elif kind == "cell":
                out["cells"].append(rec)
            elif kind == "state":
                out["states"].append((float(rec["time_s"]), int(rec["goal"]), float(rec["x_m"]),
                                      float(rec["y_m"]), float(rec["z_m"])))
            elif kind == "goal_event":
                out["events"].append(rec)
            elif kind == "crash":
                out["crash"] = rec
            elif kind == "end":
                out["end"] = rec
    if out["end"] is None:
        fail("'%s' has no end record (an incomplete replay)" % path)
    return out


def distance_to_solid(p, solid):
    """Euclidean distance from point p to a solid of the log (box with yaw, or cylinder)."""
    if solid[0] == "box":
        _, _, cx, cy, cz, sx, sy, sz, yaw = solid
        dx, dy = p[0] - cx, p[1] - cy
        c, s = math.cos(-yaw), math.sin(-yaw)
        lx, ly, lz = c * dx - s * dy, s * dx + c * dy, p[2] - cz
        ex = max(abs(lx) - sx / 2, 0.0)
        ey = max(abs(ly) - sy / 2, 0.0)
        ez = max(abs(lz) - sz / 2, 0.0)
        return math.sqrt(ex * ex + ey * ey + ez * ez)
    _, _, bx, by, bz, r, h = solid
    radial = max(math.hypot(p[0] - bx, p[1] - by) - r, 0.0)
    vertical = max(bz - p[2], p[2] - (bz + h), 0.0)
    return math.hypot(radial, vertical)


def nearest_solid(p, solids):
    return min((distance_to_solid(p, s) for s in solids), default=float("inf"))


def replay(args):
    os.makedirs(args.logs, exist_ok=True)
    todo = {}
    for folder in args.runs:
        run = load_run(folder, args.phase)
        for m in run["missions"]:
            crashed = m["crashed"] not in ("0", "")
            timed_out = m["params"] in args.timeouts and int(m["goals_timed_out"]) > 0
            if crashed or timed_out:
                todo.setdefault(flown_key(m), (run, m))
    failures = 0
    for n, (key, (run, m)) in enumerate(sorted(todo.items())):
        out = os.path.join(args.logs, key)
        log = os.path.join(out, "flight.log")
        if not os.path.isfile(log):
            p = run["params"]
            yaml_path = os.path.join(args.logs, key + ".yaml")
            with open(yaml_path, "w") as f:
                f.write(risk_yaml(m, p["clearance"]))
            cmd = ["nice", "-n", str(args.nice), args.riskplan, "fly", "--world", p["world"],
                   "--strategy", p["strategy"], "--goals", p["goals"], "--gusts", p["gusts"],
                   "--cruise-speed", p["cruise-speed"], "--goal-timeout", p["goal-timeout"],
                   "--lambda", p["crash-cost"], "--max-expansions", str(args.max_expansions),
                   "--risk-params", yaml_path,
                   "--seed", m["mission_seed"], "--no-plots", "--no-progress", "--overwrite",
                   "--out", out] + (["--clearance"] if p["clearance"] == "true" else [])
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                  text=True)
            if not os.path.isfile(log):
                failures += 1
                sys.stderr.write("replay of %s failed: %s\n" % (key, done.stderr.strip()[-300:]))
                continue
        rec = parse_log(log)
        same = (abs(float(rec["end"]["time_s"]) - float(m["simulated_time_s"])) < 1e-3 and
                rec["end"]["goals_reached"] == m["goals_reached"] and
                (rec["crash"] is not None) == (m["crashed"] not in ("0", "")))
        print("%3d/%d %s %s" % (n + 1, len(todo), key, "repeats" if same else "DIFFERS"))
        if not same:
            failures += 1
    if failures:
        fail("%d replays failed or differ from the recorded flights" % failures)


def side_label(run_name, params):
    if params != "fitted":
        return SIDE_NAMES.get(params, params)
    return "calibrated (%s)" % run_name


def crash_row(rec):
    c = rec["crash"]
    goal = int(c["goal"])
    p = (float(c["x_m"]), float(c["y_m"]), float(c["z_m"]))
    g = rec["goals"].get(goal)
    to_goal = math.dist(p, g) if g else float("inf")
    goal_solid = nearest_solid(g, rec["solids"]) if g else float("inf")
    t = float(c["time_s"])
    cell = None
    for cr in rec["cells"]:
        if float(cr["time_s"]) <= t + 1e-9:
            cell = cr
    attribution = c["attribution"]
    if attribution == "unobserved":
        cls = "blind"
    elif attribution == "follower":
        cls = "deviation-ground" if c["nearest"] == "ground" else "deviation-solid"
    elif attribution == "accepted-risk":
        cls = "accepted-risk"
    elif attribution == "planner":
        cls = "illegal-path"
    else:
        cls = attribution
    before = [pl for pl in rec["plans"] if float(pl["time_s"]) <= t + 1e-9]
    since_plan = t - float(before[-1]["time_s"]) if before else float("nan")
    last_trigger = before[-1]["trigger"] if before else "none"
    return {"class": cls, "attribution": attribution, "since_plan": since_plan,
            "last_trigger": last_trigger, "goal": goal, "z": p[2], "nearest": c["nearest"],
            "cross_track": float(c["cross_track_m"]), "to_goal": to_goal,
            "goal_solid": goal_solid, "goal_near_solid": to_goal < 3.0 and goal_solid < 2.0,
            "cell": cell, "time": t}


def leg_states(rec, goal):
    return [s for s in rec["states"] if s[1] == goal]


def timeout_row(rec, event):
    goal = int(event["goal"])
    g = rec["goals"][goal]
    plans = [p for p in rec["plans"] if int(p["goal"]) == goal]
    states = leg_states(rec, goal)
    closest = min((math.dist(s[2:], g) for s in states), default=float("inf"))
    goal_repaired = sum(1 for p in plans if p["goal_repaired"] == "1")
    start_repaired = sum(1 for p in plans if p["start_repaired"] == "1")
    failed = [p for p in plans if p["status"] != "solved"]
    last = plans[-1]["status"] if plans else "none"
    straight = math.dist(states[0][2:], g) if states else float("nan")
    if goal_repaired and closest < 2.0:
        cls = "goal-in-clearance"
    elif last != "solved":
        cls = "goal-unreachable (%s)" % last
    elif plans and start_repaired > len(plans) / 2:
        cls = "start-in-clearance"
    else:
        cls = "no-progress"
    blocked = sum(1 for p in plans if p["trigger"] == "path-blocked")
    return {"class": cls, "goal": goal, "goal_solid": nearest_solid(g, rec["solids"]),
            "blocked": blocked,
            "closest": closest, "plans": len(plans), "failed": len(failed),
            "goal_repaired": goal_repaired, "start_repaired": start_repaired,
            "distance": float(event["distance_m"]), "straight": straight, "last": last}


def print_table(header, rows):
    print("| " + " | ".join(header) + " |")
    print("| " + " | ".join("---" for _ in header) + " |")
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")
    print()


def report(args):
    crashes = []   # (side, run, seed, row)
    timeouts = []  # (side, run, seed, goal outcome row from the log)
    default_ids = set()
    missing = 0
    disagree = 0
    for folder in args.runs:
        run = load_run(folder, args.phase)
        for m in run["missions"]:
            crashed = m["crashed"] not in ("0", "")
            timed_out = m["params"] in args.timeouts and int(m["goals_timed_out"]) > 0
            if not (crashed or timed_out):
                continue
            side = side_label(run["name"], m["params"])
            if m["params"] == "default":
                # The defaults side is the same missions in every run folder: count it once.
                ident = flown_key(m)
                if ident in default_ids:
                    continue
                default_ids.add(ident)
            log = os.path.join(args.logs, flown_key(m), "flight.log")
            if not os.path.isfile(log):
                missing += 1
                continue
            rec = parse_log(log)
            if crashed:
                if rec["crash"] is None:
                    fail("'%s' has no crash record, but missions.csv says crashed" % log)
                row = crash_row(rec)
                # Runs made since missions.csv records the class: the replay must agree with it.
                if m.get("crash_attribution") not in (None, row["attribution"]):
                    disagree += 1
                    sys.stderr.write("%s: run %s (%s): missions.csv says %s, the replay %s\n" %
                                     (folder, m["run"], m["params"], m["crash_attribution"],
                                      row["attribution"]))
                crashes.append((side, m["run"], m["mission_seed"], row))
            if timed_out:
                for e in rec["events"]:
                    if e["outcome"] == "timed-out":
                        row = timeout_row(rec, e)
                        # The same goal of the same mission on the defaults side (paired).
                        row["defaults"] = next(
                            (g["outcome"] for g in run["goals"]
                             if g["params"] == "default" and g["mission_seed"] ==
                             m["mission_seed"] and g["goal"] == e["goal"]), "-")
                        timeouts.append((side, m["run"], m["mission_seed"], row))
    if missing:
        fail("%d missions have no replayed log under '%s' (run replay first)" % (missing, args.logs))
    if disagree:
        sys.stderr.write("calibration_causes.py: %d crash classes differ from missions.csv\n" %
                         disagree)
        sys.exit(1)

    sides = []
    for s, *_ in crashes + timeouts:
        if s not in sides:
            sides.append(s)
    crash_classes = ["blind", "deviation-ground", "deviation-solid", "accepted-risk",
                     "illegal-path"]
    crash_classes += sorted({r["class"] for *_, r in crashes} - set(crash_classes))
    print("## Crashes by cause (%s missions)\n" %
          ("held-out" if args.phase == "evaluate" else args.phase))
    csides = [s for s in sides if any(c[0] == s for c in crashes)]
    rows = []
    for cls in crash_classes:
        counts = [sum(1 for c in crashes if c[0] == s and c[3]["class"] == cls) for s in csides]
        rows.append([cls] + counts + [sum(counts)])
    for flag in ("goal_near_solid",):
        counts = [sum(1 for c in crashes if c[0] == s and c[3][flag]) for s in csides]
        rows.append(["(of these: goal near a solid)"] + counts + [sum(counts)])
    rows.append(["all crashes"] + [sum(1 for c in crashes if c[0] == s) for s in csides] +
                [len(crashes)])
    print_table(["cause"] + csides + ["all"], rows)

    print("Crash altitude and distance from the planned path at impact (median [min, max]):\n")
    rows = []
    for s in csides:
        mine = [c[3] for c in crashes if c[0] == s]
        zs = sorted(r["z"] for r in mine)
        ds = sorted(r["cross_track"] for r in mine)
        low = sum(1 for r in mine if r["z"] < 1.0)
        rows.append([s, len(mine), "%.2f [%.2f, %.2f]" % (zs[len(zs) // 2], zs[0], zs[-1]),
                     low, "%.2f [%.2f, %.2f]" % (ds[len(ds) // 2], ds[0], ds[-1])])
    print_table(["side", "crashes", "altitude m", "below 1 m", "off the path m"], rows)

    if args.verbose:
        print("Every crash:\n")
        rows = []
        for s, run, seed, r in crashes:
            cell = r["cell"] or {}
            rows.append([s, run, seed, r["goal"], r["class"], r["nearest"], "%.2f" % r["z"],
                         "%.2f" % r["cross_track"], cell.get("known", ""),
                         cell.get("occupancy", ""), cell.get("risk", ""),
                         "%.1f" % r["to_goal"], "%.1f" % r["goal_solid"],
                         "%.2f" % r["since_plan"], r["last_trigger"]])
        print_table(["side", "run", "seed", "goal", "cause", "nearest", "z m", "off path m",
                     "cell known", "cell occupancy", "cell risk", "to goal m", "goal to solid m",
                     "s since plan", "its trigger"], rows)

    if timeouts:
        print("## Goal time-outs by cause (sides given with --timeouts)\n")
        tsides = [s for s in sides if any(t[0] == s for t in timeouts)]
        tclasses = sorted({t[3]["class"] for t in timeouts})
        rows = []
        for cls in tclasses:
            counts = [sum(1 for t in timeouts if t[0] == s and t[3]["class"] == cls)
                      for s in tsides]
            rows.append([cls] + counts)
        rows.append(["all time-outs"] + [sum(1 for t in timeouts if t[0] == s) for s in tsides])
        print_table(["cause"] + tsides, rows)
        outcomes = sorted({t[3]["defaults"] for t in timeouts})
        print("The same goals on the defaults side (paired missions):\n")
        rows = []
        for s in tsides:
            for cls in tclasses:
                mine = [t[3] for t in timeouts if t[0] == s and t[3]["class"] == cls]
                rows.append([s, cls] + [sum(1 for r in mine if r["defaults"] == o)
                                        for o in outcomes])
        print_table(["side", "cause"] + ["defaults: " + o for o in outcomes], rows)
        if args.verbose:
            rows = []
            for s, run, seed, r in timeouts:
                rows.append([s, run, seed, r["goal"], r["class"], "%.1f" % r["goal_solid"],
                             "%.1f" % r["closest"], r["plans"], r["failed"], r["goal_repaired"],
                             r["start_repaired"], r["blocked"], "%.0f" % r["distance"],
                             "%.0f" % r["straight"], r["defaults"]])
            print_table(["side", "run", "seed", "goal", "cause", "goal to solid m",
                         "closest m", "plans", "failed", "goal repaired", "start repaired",
                         "path-blocked plans", "flown m", "straight m", "defaults"], rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("replay", "report"):
        p = sub.add_parser(name)
        p.add_argument("runs", nargs="+", help="run folders of `experiment calibration`")
        p.add_argument("--logs", required=True, help="folder of the replayed flight logs")
        p.add_argument("--phase", default="evaluate", choices=["evaluate", "train", "any"],
                       help="the missions of this phase (default: the held-out ones)")
        p.add_argument("--timeouts", action="append", default=[],
                       help="also the timed-out missions of this side (default, mis-set, "
                       "fitted); repeat")
        if name == "replay":
            p.add_argument("--riskplan", required=True, help="the riskplan binary")
            p.add_argument("--max-expansions", type=int, default=5000,
                           help="the experiment's budget per plan (LoopSettings)")
            p.add_argument("--nice", type=int, default=10)
        else:
            p.add_argument("--verbose", action="store_true", help="one row per crash/time-out")
    args = parser.parse_args()
    if args.command == "replay":
        replay(args)
    else:
        report(args)


if __name__ == "__main__":
    main()
