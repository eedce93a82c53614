#!/usr/bin/env bash
# The main job: installs missing Debian packages, builds the riskplan program (Release, in build/;
# scripts/test.sh builds the tests), then runs the demonstration
#   build/bin/riskplan demo --out results/demo
# one 5-goal mission in the built-in default world flown with the staged pipeline from scratch and
# with D* Lite: a comparison table on stdout, CSVs, summary.md and plots in results/demo/.
# Arguments, if any, are passed to build/bin/riskplan instead of that job:
#   scripts/run.sh --help
#   scripts/run.sh scenarios --map tests/data/movingai/2d/arena.map \
#     --scen tests/data/movingai/2d/arena.map.scen --out results/arena.csv
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

riskplan_install_dependencies
riskplan_configure build -DCMAKE_BUILD_TYPE=Release
cmake --build "$RISKPLAN_ROOT/build" -j "$RISKPLAN_JOBS" --target riskplan

cli="$RISKPLAN_ROOT/build/bin/riskplan"
if [[ ! -x "$cli" ]]; then
  riskplan_log "build/bin/riskplan was not built: this checkout has no experiments/ CLI yet"
  exit 1
fi
if (($# > 0)); then
  exec "$cli" "$@"  # from the caller's folder, so relative paths mean what they say
fi
cd "$RISKPLAN_ROOT"
mkdir -p results
exec "$cli" demo --out results/demo
