#!/bin/bash
# Runs one libFuzzer target (fuzz/README.md) for SECONDS seconds:
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]
# TARGET is a name from fuzz/CMakeLists.txt (movingai_map, movingai_scen, voxmap, world_yaml,
# flight_log, record_csv, risk_params, experiment_csv). The first run configures build-fuzz/ with
# clang-14, the libraries instrumented for coverage, ASan and UBSan (Debian packages clang-14 and
# libclang-rt-14-dev). The seed corpus fuzz/corpus/TARGET/ is read; new inputs go to
# build-fuzz/corpus/TARGET/ and crashes to build-fuzz/findings/TARGET/ (each becomes a regression
# test: copy it into fuzz/corpus/TARGET/ and add a unit test for the fixed case).
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
target=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RISKPLAN_FUZZ_BUILD:-$root/build-fuzz}
[[ -d $root/fuzz/corpus/$target ]] || { echo "fuzz.sh: no target '$target' (fuzz/corpus/)" >&2; exit 2; }
command -v clang++-14 >/dev/null || { echo "fuzz.sh: needs clang++-14 (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
if [[ ! -f $build/CMakeCache.txt ]]; then
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DRISKPLAN_BUILD_FUZZERS=ON -DRISKPLAN_BUILD_TESTS=OFF -DRISKPLAN_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" -j"${RISKPLAN_JOBS:-2}" --target "${target}_fuzzer"
mkdir -p "$build/corpus/$target" "$build/findings/$target"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$build/fuzz/${target}_fuzzer" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
  -timeout=10 -artifact_prefix="$build/findings/$target/" -print_final_stats=1 "$@" \
  "$build/corpus/$target" "$root/fuzz/corpus/$target"
