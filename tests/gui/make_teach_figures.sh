#!/bin/bash
# Regenerates docs/teach/*.png: every step of the Teach view rendered headless by
# `mien teach` (OSMesa, no display), on the bundled default face, for slides and docs.
#   tests/gui/make_teach_figures.sh BUILD/mien [OUT_DIR]
set -euo pipefail
MIEN=${1:?usage: make_teach_figures.sh path/to/mien [out_dir]}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OUT=${2:-$ROOT/docs/teach}
export MIEN_ASSETS=${MIEN_ASSETS:-$ROOT/assets}
M=$MIEN_ASSETS/models
mkdir -p "$OUT"
"$MIEN" teach --step 1 -o "$OUT/step1_points.png"
"$MIEN" teach --step 2 -o "$OUT/step2_frame.png"
"$MIEN" teach --step 3 --model "$M/rbn1.json" -o "$OUT/step3_network_rbn1.png"
"$MIEN" teach --step 3 --model "$M/rbn2.json" --emotion happy=0.5,surprised=0.5 -o "$OUT/step3_network_rbn2.png"
"$MIEN" teach --step 3 --emotion happy=0.8,surprised=0.5 -o "$OUT/step3_network_additive.png"
# Step 4: the paper's mixture (happy + surprised at 1, 1) and RBN1's weakest degree (happy 0.6).
"$MIEN" teach --step 4 --emotion happy=0.6 -o "$OUT/step4_rbn1_rbn2_additive.png"
"$MIEN" teach --step 5 --emotion happy=0.8,surprised=0.4 -o "$OUT/step5_displacements.png"
"$MIEN" teach --step 6 --emotion happy=0.8,surprised=0.4 -o "$OUT/step6_warp.png"
"$MIEN" teach --step 3 --presenter --model "$M/rbn1.json" -o "$OUT/step3_presenter.png"
