#!/usr/bin/env bash
# The main job: installs missing Debian packages, builds riskplan (Release, in build/), then runs
#   build/bin/riskplan scenarios --map tests/data/movingai/2d/arena.map \
#     --scen tests/data/movingai/2d/arena.map.scen --out results/arena.csv
# Arguments, if any, are passed to build/bin/riskplan instead of that job:
#   scripts/run.sh --help
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

riskplan_install_dependencies
riskplan_configure build -DCMAKE_BUILD_TYPE=Release
riskplan_build build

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
exec "$cli" scenarios --map tests/data/movingai/2d/arena.map \
  --scen tests/data/movingai/2d/arena.map.scen --out results/arena.csv
