#!/bin/bash
# Regenerates docs/screenshots/*.png: the app under Xvfb, driven by --exec command
# scripts (the same commands as the menus), each job in its own run, on the bundled
# default face (assets/faces/london_011.jpg) and, for Train, three London Set subjects
# (data/london: neutral + smile photos, FCP30 from fcp30.csv's dlib rows).
#   tests/gui/make_screenshots.sh BUILD/mien [OUT_DIR]
set -euo pipefail
MIEN=${1:?usage: make_screenshots.sh path/to/mien [out_dir]}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OUT=${2:-$ROOT/docs/screenshots}
export MIEN_ASSETS=${MIEN_ASSETS:-$ROOT/assets}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export XDG_CONFIG_HOME=$WORK/config
mkdir -p "$OUT" "$WORK/demo" "$WORK/london"
cp "$MIEN_ASSETS/faces/london_011.jpg" "$WORK/demo/face.jpg"
cp "$MIEN_ASSETS/faces/london_011.fcp.json" "$WORK/demo/face.fcp.json"
sed -i 's/"london_011.jpg"/"face.jpg"/' "$WORK/demo/face.fcp.json"
# Three subjects' photos with their annotations beside them (guilib.london_face).
python3 - "$HERE" "$WORK/london" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import guilib
for s in ("001", "002", "004"):
    for e in ("neutral", "smile"):
        guilib.london_face(sys.argv[2], s, e)
PY

shot() {  # shot NAME ARGS... : runs the app until its script quits
  local name=$1; shift
  timeout 90 xvfb-run -a -s "-screen 0 1280x800x24" "$MIEN" --window-size 1280x800 --no-autosave "$@"
  echo "wrote $OUT/$name.png"
}

# Annotate: 18 of 30 points placed (brows and eyes), the next one lit; the view has
# zoomed to the mouth, where the points crowd; numbers and contour lines on.
remove12=$(for i in $(seq 12); do printf 'edit.remove-last-point; '; done)
shot annotate "$WORK/demo/face.jpg" --view annotate --exec "wait 3; $remove12 view.point-numbers; view.contours;
  wait 3; app.screenshot $OUT/annotate.png; wait 2; file.quit-discard"

L=$WORK/london
shot train "$L/001_neutral.jpg" --exec "wait 3; train.new;
  train.add-subject $L/001_neutral.jpg; train.add-expressive $L/001_smile.jpg; train.label 0 0 happy=1;
  train.add-subject $L/002_neutral.jpg; train.add-expressive $L/002_smile.jpg; train.label 1 0 happy=1;
  train.add-subject $L/004_neutral.jpg; train.add-expressive $L/004_smile.jpg; train.label 2 0 happy=1;
  train.run; wait 5; app.screenshot $OUT/train.png; wait 2; file.quit-discard"

shot mix --view mix --exec "wait 3; mix.preset.happy; view.points; wait 3;
  app.screenshot $OUT/mix.png; wait 2; file.quit-discard"

shot mix-mesh --view mix --exec "wait 3; mix.warp triangles; mix.preset.surprised; view.mesh; wait 3;
  app.screenshot $OUT/mix-mesh.png; wait 2; file.quit-discard"

shot teach --view teach --exec "wait 3; model.load $MIEN_ASSETS/models/rbn1.json; mix.set happy=0.8; teach.step 3; wait 3;
  app.screenshot $OUT/teach.png; wait 2; file.quit-discard"
