#!/bin/bash
# scripts/calibration_causes.py end to end: a short training run of `experiment calibration` at
# gusts that crash a mission; `replay` must repeat every crashed mission with `riskplan fly`
# (the script checks simulated time, crash and goals reached against missions.csv), and `report`
# must give each crash the class that the experiment recorded in flight (crash_attribution; the
# script exits 1 on a difference) and count as many crashes as missions.csv has. A folder without
# missions.csv is refused naming the file.
# Usage: calibration_causes_test.sh RISKPLAN WORK_DIR
set -euo pipefail
riskplan=$1
work=$2
script=$(dirname "$0")/../../scripts/calibration_causes.py
rm -rf "$work"
mkdir -p "$work"
"$riskplan" experiment calibration --quick --phase train --runs 2 --gusts 12 --goals 2 --seed 3 \
  --no-progress --out "$work/run" > "$work/run.log"
crashed=$(grep -v '^#' "$work/run/missions.csv" |
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "crashed") c = i; next } $c == 1 { n++ }
           END { print n + 0 }')
if [ "$crashed" -lt 1 ]; then
  echo "no mission crashed: the test needs one"
  exit 1
fi
python3 "$script" replay --phase train --riskplan "$riskplan" --logs "$work/logs" "$work/run"
python3 "$script" report --phase train --logs "$work/logs" "$work/run" > "$work/report.md"
cat "$work/report.md"
grep -q "^| all crashes | $crashed | $crashed |$" "$work/report.md"
mkdir -p "$work/empty"
if python3 "$script" report --logs "$work/logs" "$work/empty" 2> "$work/err.txt"; then
  echo "a folder without missions.csv was accepted"
  exit 1
fi
grep -q "empty/missions.csv" "$work/err.txt"
echo "ok"
