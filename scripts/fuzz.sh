#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz) for a bounded time each and reports the
# executions per parser. Builds them first (clang, -DMIEN_FUZZ=ON) unless told not to.
#   scripts/fuzz.sh [SECONDS_PER_PARSER] [PARSER...]     default 10 s, every parser
#   MIEN_FUZZ_BUILD=dir   build directory (default build-fuzz)
#   MIEN_FUZZ_RUNS=N      stop each parser after N executions (or SECONDS, whichever first)
#   MIEN_FUZZ_JOBS=N      parsers run side by side (default 1)
#   MIEN_FUZZ_TIMEOUT=S   one input taking longer is a finding (default 10 s; on a shared
#                         machine at load 16 a 2 KB training set once took 14 s under ASan)
# New interesting inputs go to a scratch corpus, never into the repository's seeds.
# A crash leaves its input in $build/fuzz-artifacts/<parser>/ and the script fails:
# add that input to tests/fuzz/crashes/<parser>/ when fixing it (the replay test keeps it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
shift || true
build=${MIEN_FUZZ_BUILD:-build-fuzz}
parsers=("$@")
if [ ${#parsers[@]} -eq 0 ]; then
  parsers=(annotation_json annotation_pts annotation_tem training_set model_rbn1 model_rbn2 model_additive
           triangles png jpeg schema)
fi

if [ -z "${MIEN_FUZZ_NO_BUILD:-}" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DMIEN_FUZZ=ON -DMIEN_BUILD_APP=OFF -DMIEN_BUILD_BENCH=OFF > /dev/null
  cmake --build "$build" --target mien_fuzz_targets
fi

run_one() {
  local parser=$1 scratch="$build/fuzz-corpus/$1" artifacts="$build/fuzz-artifacts/$1/"
  mkdir -p "$scratch" "$artifacts"
  local limit=(-max_total_time="$seconds")
  [ -n "${MIEN_FUZZ_RUNS:-}" ] && limit+=(-runs="$MIEN_FUZZ_RUNS")  # whichever comes first
  local log="$build/fuzz-$parser.log"
  if MIEN_ASSETS="$PWD/assets" ASAN_OPTIONS=detect_leaks=1 "$build/tests/fuzz/fuzz_$parser" "$scratch" \
       "tests/fuzz/corpus/$parser" "${limit[@]}" -timeout="${MIEN_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$artifacts" -print_final_stats=1 > "$log" 2>&1; then
    local runs
    runs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
    printf '%-16s %12s executions, no crash\n' "$parser" "${runs:-?}"
  else
    printf '%-16s CRASH or error, see %s and %s\n' "$parser" "$log" "$artifacts"
    return 1
  fi
}

status=0
jobs=${MIEN_FUZZ_JOBS:-1}
running=0
for parser in "${parsers[@]}"; do
  run_one "$parser" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || status=1; running=$((running - 1)); fi
done
while [ "$running" -gt 0 ]; do wait -n || status=1; running=$((running - 1)); done
exit $status
