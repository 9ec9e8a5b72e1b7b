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
    -DCMAKE_CXX_COMPILER=clang++ -DMIEN_FUZZ=ON -DMIEN_BUILD_APP=OFF -DMIEN_BUILD_BENCH=OFF \
    -DCMAKE_UNITY_BUILD=ON > /dev/null  # as setup.sh: batches of 8 files, half the compile time
  cmake --build "$build" --target mien_fuzz_targets
fi

# The largest input each parser is fed (libFuzzer truncates longer corpus files). Under
# ASan, UBSan and libFuzzer's comparison tracing an input costs about its size (the JSON
# lexer is instrumented per character): the bundled 42 KB rbn1 takes 7.5 ms of CPU an
# execution, a 7 KB rbn1 of 4 centres 1.3 ms. So each cap is just above the largest
# complete seed that must fit, and the models have small complete seeds (3-4 centres, a
# non-empty correction, outputs the load check refuses) that reach the checks the bundled
# 31-centre rbn1 (42 KB) and additive model (29 KB) reach; those two stay as seeds, fed as
# their first 12 KB. Coverage before and after: tests/fuzz/README.md. Pictures keep 64 KB:
# larger images reach more of the decoders, and the decoders are fast.
max_len_for() {
  case $1 in
    annotation_json|annotation_pts|annotation_tem|triangles) echo 4096 ;;  # seeds up to 3.2 KB (a 189-point .tem)
    training_set|schema) echo 8192 ;;                                       # seeds up to 6 KB; fcp30.json is 5 KB
    model_rbn1|model_rbn2|model_additive) echo 12288 ;;                     # the bundled rbn2 (11 KB) fits whole
    *) echo 65536 ;;                                                        # png, jpeg
  esac
}
# ASan's quarantine (freed blocks kept poisoned to catch a use after free) is 256 MB by
# default: recycling that much memory made a fifth to two fifths of each run system time
# (page faults), and runs 1.25-1.8 times slower. 16 MB is still far more than a 12 KB JSON
# input can allocate, so a use after free within an input is still caught (a decoded
# picture's buffer over 16 MB is unmapped when freed: a use after that faults anyway).
asan_options=detect_leaks=1:quarantine_size_mb=16

run_one() {
  local parser=$1 scratch="$build/fuzz-corpus/$1" artifacts="$build/fuzz-artifacts/$1/"
  mkdir -p "$scratch" "$artifacts"
  local limit=(-max_total_time="$seconds")
  [ -n "${MIEN_FUZZ_RUNS:-}" ] && limit+=(-runs="$MIEN_FUZZ_RUNS")  # whichever comes first
  local log="$build/fuzz-$parser.log"
  if MIEN_ASSETS="$PWD/assets" ASAN_OPTIONS=$asan_options "$build/tests/fuzz/fuzz_$parser" "$scratch" \
       "tests/fuzz/corpus/$parser" "${limit[@]}" -timeout="${MIEN_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
       -max_len="$(max_len_for "$parser")" -artifact_prefix="$artifacts" -print_final_stats=1 > "$log" 2>&1; then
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
