#!/usr/bin/env bash
# Builds a libFuzzer target with clang in build-fuzz/ and runs it on its
# corpus for RUNS inputs (default 200000): TARGET "project" (the default,
# tests/fuzz/fuzz_project.cpp: a project file through the loader, the solver
# and every output, from the project corpus) or "drawing"
# (tests/fuzz/fuzz_drawing.cpp: a DXF or GeoJSON drawing through the reader
# and the import, from tests/data/drawings/ and assets/mga/'s drawing). The
# inputs are shared among two fuzzing processes per core (libFuzzer's own loop
# is single-threaded; inputs differ in cost, and with two a core one that
# finishes early leaves its core to the others), each in a scratch copy of the
# corpus so the sources stay as they are.
#   tools/fuzz.sh [RUNS] [TARGET]   (HAULPATH_FUZZ_SEED=N fixes libFuzzer's
#                                    seeds: N for the first process, N+1 ...)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-200000}"
target="${2:-project}"
case "$target" in
  project) seeds=(tests/data/project/*.json tests/data/cli/*.json assets/demo/demo.json) ;;
  drawing) seeds=(tests/data/drawings/* assets/mga/barriers.dxf) ;;
  *) echo "tools/fuzz.sh: no fuzzing target \"$target\" (project or drawing)" >&2; exit 2 ;;
esac
if ! command -v clang++ >/dev/null; then
  echo "tools/fuzz.sh: clang++ is not installed (Debian: clang); nothing to do" >&2
  exit 0
fi
generator=()
[ -f build-fuzz/CMakeCache.txt ] || ! command -v ninja >/dev/null || generator=(-GNinja)
cmake "${generator[@]}" -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DHAULPATH_BUILD_FUZZ=ON \
  -DHAULPATH_BUILD_APP=OFF -DHAULPATH_BUILD_TESTS=OFF -DHAULPATH_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "fuzz_$target"
jobs=$((2 * $(nproc)))
[ "$jobs" -gt "$runs" ] && jobs="$runs"
[ "$jobs" -lt 1 ] && jobs=1
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# Each input within 60 s and 2 GB, or the run fails. The work an input may
# cost is bounded by counted budgets (the planner's steps and checks), not by
# time; the timeout only tells a hang from that bounded work. The most found
# so far: the demo's pad with a turning radius of 150 m, where no route
# fits and the planner spends each route's whole budget, solved again for
# each case of the client report's sensitivity, takes 12 s alone under the
# sanitizers, and twice that with two fuzzing processes a core. The fuzzers' logs are long:
# they go to build-fuzz/fuzz-TARGET-K.log, shown only when a run fails.
echo "Fuzzing the $target pipeline with $runs inputs in $jobs processes (logs: build-fuzz/fuzz-$target-K.log)"
pids=()
for ((k = 1; k <= jobs; k++)); do
  corpus="$scratch/corpus-$k"
  mkdir -p "$corpus"
  cp "${seeds[@]}" "$corpus"/
  share=$((runs / jobs + (k <= runs % jobs ? 1 : 0)))
  seed=()
  [ -n "${HAULPATH_FUZZ_SEED:-}" ] && seed=(-seed="$((HAULPATH_FUZZ_SEED + k - 1))")
  "./build-fuzz/tests/fuzz/fuzz_$target" -runs="$share" -timeout=60 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$PWD/build-fuzz/fuzz-$target-$k-" "${seed[@]}" "$corpus" \
    >"build-fuzz/fuzz-$target-$k.log" 2>&1 &
  pids+=("$!")
done
failed=0
for ((k = 1; k <= jobs; k++)); do
  if ! wait "${pids[$((k - 1))]}"; then
    tail -n 80 "build-fuzz/fuzz-$target-$k.log"
    echo "tools/fuzz.sh: fuzzing process $k found a failing input (above; saved as build-fuzz/fuzz-$target-$k-*)" >&2
    failed=1
  fi
done
[ "$failed" -eq 0 ] || exit 1
for ((k = 1; k <= jobs; k++)); do
  echo "process $k:"
  grep -E '^(Done|stat::(number_of_executed_units|slowest_unit_time_sec|peak_rss_mb))' "build-fuzz/fuzz-$target-$k.log"
done
