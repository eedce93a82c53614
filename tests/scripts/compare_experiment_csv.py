#!/usr/bin/python3
"""Checks that two experiment result folders hold the same tables, timing columns aside.

    compare_experiment_csv.py EXPECTED_DIR ACTUAL_DIR

Every *.csv of EXPECTED_DIR must exist in ACTUAL_DIR with the same header row and the same rows
in the same order, compared cell by cell except in the columns that the file's
`# timing_columns` line names (wall-clock times, the only ones allowed to differ between two runs
with one seed). The `#` provenance lines are not compared, apart from seed, runs, quick and the
parameters, which must agree. Prints what it compared; exits 1 with the first difference.
"""
import csv
import pathlib
import sys

COMPARED_KEYS = ("experiment", "seed", "runs", "quick")


def read(path):
    meta, rows = {}, []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                key, _, value = line[1:].strip().partition(" ")
                meta[key] = value
            else:
                lines.append(line)
    rows = list(csv.reader(lines))
    if not rows:
        sys.exit(f"{path}: no header row")
    return meta, rows[0], rows[1:]


def main(expected_dir, actual_dir):
    expected = sorted(pathlib.Path(expected_dir).glob("*.csv"))
    if not expected:
        sys.exit(f"{expected_dir}: no *.csv to compare")
    actual_names = sorted(p.name for p in pathlib.Path(actual_dir).glob("*.csv"))
    if actual_names != [p.name for p in expected]:
        sys.exit(f"tables differ: {[p.name for p in expected]} vs {actual_names}")
    total_rows = 0
    for e in expected:
        a = pathlib.Path(actual_dir) / e.name
        e_meta, e_header, e_rows = read(e)
        a_meta, a_header, a_rows = read(a)
        for key in list(COMPARED_KEYS) + [k for k in e_meta if k.startswith("parameter.")]:
            if e_meta.get(key) != a_meta.get(key):
                sys.exit(f"{a}: # {key} is {a_meta.get(key)!r}, expected {e_meta.get(key)!r}")
        if e_header != a_header:
            sys.exit(f"{a}: header {a_header} differs from {e_header}")
        timing = set(filter(None, e_meta.get("timing_columns", "").split(",")))
        keep = [i for i, name in enumerate(e_header) if name not in timing]
        if len(e_rows) != len(a_rows):
            sys.exit(f"{a}: {len(a_rows)} rows, expected {len(e_rows)}")
        for n, (er, ar) in enumerate(zip(e_rows, a_rows), start=1):
            for i in keep:
                if er[i] != ar[i]:
                    sys.exit(f"{a}: row {n}, column {e_header[i]}: {ar[i]!r}, expected {er[i]!r}")
        total_rows += len(e_rows)
        print(f"{e.name}: {len(e_rows)} rows, {len(keep)} of {len(e_header)} columns equal "
              f"(timing columns skipped: {','.join(sorted(timing)) or 'none'})")
    if total_rows == 0:
        sys.exit("no data rows compared")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
