# shellcheck shell=bash
# Shared by scripts/run.sh, scripts/test.sh and .ci/run; source it, do not run it.
# Functions: riskplan_install_dependencies, riskplan_configure DIR [cmake args...],
# riskplan_build DIR, riskplan_ctest DIR [CTEST_ARGS...], riskplan_summary_line DIR.

RISKPLAN_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RISKPLAN_JOBS="${RISKPLAN_JOBS:-$(nproc)}"

riskplan_log() { printf '[riskplan] %s\n' "$*" >&2; }

# The packages of scripts/packages.txt that are not installed ("dpkg -s" says so).
riskplan_missing_packages() {
  local pkg status
  while read -r pkg; do
    pkg="${pkg%%#*}"
    pkg="${pkg//[[:space:]]/}"
    [[ -z "$pkg" ]] && continue
    # Captured first: "dpkg -s | grep -q" can die of SIGPIPE under pipefail and look missing.
    status="$(dpkg -s "$pkg" 2>/dev/null || true)"
    if ! grep -q '^Status: install ok installed' <<<"$status"; then
      printf '%s\n' "$pkg"
    fi
  done <"$RISKPLAN_ROOT/scripts/packages.txt"
}

# Installs what is missing with apt-get: as root directly, otherwise through sudo if there is one.
# apt-get update runs once, and only when something is missing.
riskplan_install_dependencies() {
  if ! command -v dpkg >/dev/null 2>&1; then
    riskplan_log "no dpkg here (not Debian?): install the packages in scripts/packages.txt by hand"
    return 0
  fi
  local missing
  mapfile -t missing < <(riskplan_missing_packages)
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  riskplan_log "installing missing Debian packages: ${missing[*]}"
  local -a as_root=()
  if ((EUID != 0)); then
    if command -v sudo >/dev/null 2>&1; then
      as_root=(sudo)
    else
      riskplan_log "not root and no sudo: run 'apt-get install ${missing[*]}' as root, then retry"
      return 1
    fi
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Configures DIR (relative to the repository root) with the extra cmake arguments; an existing
# build folder is reused (cmake only re-runs what changed).
riskplan_configure() {
  local dir="$1"
  shift
  rm -f "$RISKPLAN_ROOT/$dir/ctest.log"  # a summary line must come from this run's ctest
  cmake -S "$RISKPLAN_ROOT" -B "$RISKPLAN_ROOT/$dir" "$@"
}

riskplan_build() {
  cmake --build "$RISKPLAN_ROOT/$1" -j "$RISKPLAN_JOBS"
}

# Runs the tests of DIR, two at a time. An empty suite fails (--no-tests=error), and a test that
# hangs fails after 10 minutes instead of stalling CI (a test's own TIMEOUT property wins). The
# output is also kept in DIR/ctest.log for riskplan_summary_line. Returns ctest's status.
riskplan_ctest() {
  local dir="$RISKPLAN_ROOT/$1"
  shift
  (cd "$dir" && ctest --output-on-failure -j2 --no-tests=error --timeout 600 "$@") 2>&1 |
    tee "$dir/ctest.log"
}

# ctest's summary line ("100% tests passed, 0 tests failed out of N") of the last riskplan_ctest
# of DIR, if there is one. Printed again last, since ctest prints label times and the list of
# failed tests after it, and CI reads the last line.
riskplan_summary_line() {
  local log="$RISKPLAN_ROOT/$1/ctest.log"
  [[ -f "$log" ]] && grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1
  return 0
}
