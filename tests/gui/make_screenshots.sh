#!/bin/bash
# Regenerates docs/screenshots/*.png: the app under Xvfb, driven by --exec command
# scripts (the same commands as the menus), each job in its own run.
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
mkdir -p "$OUT" "$WORK/demo"
cp "$MIEN_ASSETS/faces/astronaut.png" "$MIEN_ASSETS/faces/astronaut.fcp.json" "$WORK/demo/"

shot() {  # shot NAME ARGS... : runs the app until its script quits
  local name=$1; shift
  timeout 60 xvfb-run -a -s "-screen 0 1280x800x24" "$MIEN" --window-size 1280x800 --no-autosave "$@"
  echo "wrote $OUT/$name.png"
}

# A synthesized "happy" photo stands in for an expressive photo of the subject.
shot_quiet() { timeout 60 xvfb-run -a -s "-screen 0 1280x800x24" "$MIEN" --window-size 1280x800 --no-autosave "$@"; }
shot_quiet "$WORK/demo/astronaut.png" --exec "wait 3; mix.preset.happy; mix.export-frame $WORK/demo/astronaut_happy.png; wait 2; file.quit-discard"

shot annotate "$WORK/demo/astronaut.png" --view annotate --exec "wait 3;
  edit.remove-last-point; edit.remove-last-point; edit.remove-last-point; edit.remove-last-point;
  edit.remove-last-point; edit.remove-last-point; edit.remove-last-point; edit.remove-last-point;
  edit.remove-last-point; edit.remove-last-point; edit.remove-last-point; edit.remove-last-point;
  wait 3; app.screenshot $OUT/annotate.png; wait 2; file.quit-discard"

shot train "$WORK/demo/astronaut.png" --exec "wait 3; train.open-default; train.add-subject $WORK/demo/astronaut.png;
  train.add-expressive $WORK/demo/astronaut_happy.png; train.run rbn1; wait 3;
  app.screenshot $OUT/train.png; wait 2; file.quit-discard"

shot mix "$WORK/demo/astronaut.png" --view mix --exec "wait 3; mix.preset.happy; view.points; wait 3;
  app.screenshot $OUT/mix.png; wait 2; file.quit-discard"

shot mix-mesh "$WORK/demo/astronaut.png" --view mix --exec "wait 3; mix.preset.surprised; view.mesh; wait 3;
  app.screenshot $OUT/mix-mesh.png; wait 2; file.quit-discard"

shot teach "$WORK/demo/astronaut.png" --view teach --exec "wait 3; model.load $MIEN_ASSETS/models/rbn1.json; mix.set happy=0.8; teach.step 3; wait 3;
  app.screenshot $OUT/teach.png; wait 2; file.quit-discard"
