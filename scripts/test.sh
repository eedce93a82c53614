#!/usr/bin/env bash
# Installs missing Debian packages, builds riskplan (Release, in build/) and runs every test.
# Exits non-zero if a step or a test fails. Extra arguments go to the configure step, e.g.
#   scripts/test.sh -DRISKPLAN_BUILD_BENCHMARKS=OFF
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

riskplan_install_dependencies
riskplan_configure build -DCMAKE_BUILD_TYPE=Release "$@"
riskplan_build build
rc=0
riskplan_ctest build || rc=$?
riskplan_summary_line build
exit "$rc"
