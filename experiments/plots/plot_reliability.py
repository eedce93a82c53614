#!/usr/bin/env python3
"""Reliability plot of a risk-model calibration: predicted vs observed crash rate per decile of
predicted crash probability (and per altitude band), from the CSV `riskplan calibrate` writes.

    python3 experiments/plots/plot_reliability.py fitted.reliability.csv fitted.reliability.png

CSV: '#' comment lines (run description), then the columns
kind,label,traversals,observed_crashes,predicted_crashes,observed_rate,predicted_rate,
observed_low_95,observed_high_95 with kind 'decile' or 'band'. Observed intervals are Wilson 95%.
"""
import csv
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    comments, rows = [], []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                comments.append(line[1:].strip())
            elif line.strip():
                lines.append(line)
        for row in csv.DictReader(lines):
            rows.append(row)
    return comments, rows


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    comments, rows = read(argv[1])
    title = next((c for c in comments if c.startswith("model ")), "calibration")
    fig, ax = plt.subplots(figsize=(6, 6))
    top = 0.0
    for kind, marker, colour in (("decile", "o", "tab:blue"), ("band", "s", "tab:orange")):
        sel = [r for r in rows if r["kind"] == kind and int(r["traversals"]) > 0]
        if not sel:
            continue
        x = [float(r["predicted_rate"]) for r in sel]
        y = [float(r["observed_rate"]) for r in sel]
        lo = [max(0.0, yy - float(r["observed_low_95"])) for yy, r in zip(y, sel)]
        hi = [max(0.0, float(r["observed_high_95"]) - yy) for yy, r in zip(y, sel)]
        ax.errorbar(x, y, yerr=[lo, hi], fmt=marker, color=colour, capsize=3,
                    label="per %s (Wilson 95%%)" % ("risk decile" if kind == "decile" else
                                                     "altitude band / known"))
        top = max(top, max(x), max(float(r["observed_high_95"]) for r in sel))
    top = top * 1.05 if top > 0 else 1.0
    ax.plot([0, top], [0, top], "k--", lw=1, label="perfect calibration")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel("predicted crash probability per traversal")
    ax.set_ylabel("observed crash rate per traversal")
    ax.set_title("\n".join(textwrap.wrap(title, 70)), fontsize=9)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
