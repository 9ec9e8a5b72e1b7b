#!/usr/bin/env bash
# Runs tools/observer/observe.mjs on two London subjects, twice (the second run must
# come from the cache), and checks the output with check_observer.mjs.
set -euo pipefail
src="${MIEN_SOURCE_DIR:?}"
tool="$src/tools/observer"
if ! command -v node >/dev/null; then echo "SKIPPED: node is not installed"; exit 77; fi
if [ ! -d "$tool/node_modules/@vladmandic/face-api" ] || [ ! -d "$tool/node_modules/@vladmandic/human" ]; then
  echo "SKIPPED: the observer is not installed (npm ci --prefix tools/observer)"; exit 77
fi
work="${OBSERVER_WORK:?}"
rm -rf "$work" && mkdir -p "$work"
# 2 subjects, every emotion at 1, no mixtures: 2 x (7 syntheses + 2 photos) images.
args=(--mien "${MIEN:?}" --data "$src/data/london" --subjects 001,002 --strengths 1 --no-mixtures
      --cache "$work/cache" --quiet)
node "$tool/observe.mjs" "${args[@]}" --json "$work/first.json" > "$work/first.txt"
node "$tool/observe.mjs" "${args[@]}" --json "$work/second.json" > "$work/second.txt"
cat "$work/first.txt"
node "$src/tests/observer/check_observer.mjs" "$work/first.json" "$work/first.txt" "$work/second.json" "$work/second.txt"
