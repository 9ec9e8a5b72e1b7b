#!/usr/bin/env bash
# The app's Auto-place (dlib) under Xvfb: open a copy of the bundled photo with no
# annotation, run the same command the Auto-place button runs, save, quit; the saved
# annotation must hold 30 points within 3 px of the bundled (dlib-made, eye-checked) one.
# Exit 77 = skipped.
set -u
command -v xvfb-run >/dev/null || { echo "SKIPPED: xvfb-run not installed"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/mien-gui-auto.XXXXXX"); trap 'rm -rf "$work"' EXIT
cp "$MIEN_ASSETS/faces/astronaut.png" "$work/face.png"
export HOME="$work"   # recent files and settings go to a throwaway home
timeout 120 xvfb-run -a -s "-screen 0 1280x800x24" "$MIEN" "$work/face.png" --no-autosave-prompt \
  --exec "wait 1; edit.auto-place; wait 1; file.save; wait 1; file.quit-discard" > "$work/log" 2>&1
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: the app exited $rc"; cat "$work/log"; exit 1; }
grep -q "not available" "$work/log" && { echo "SKIPPED: built without dlib"; exit 77; }
[ -f "$work/face.fcp.json" ] || { echo "FAIL: nothing saved"; cat "$work/log"; exit 1; }
"$MIEN" convert "$work/face.fcp.json" "$work/auto.pts" > /dev/null || exit 1
"$MIEN" convert "$MIEN_ASSETS/faces/astronaut.fcp.json" "$work/ref.pts" > /dev/null || exit 1
paste <(sed -n '4,33p' "$work/auto.pts") <(sed -n '4,33p' "$work/ref.pts") | awk '
  { d = sqrt(($1-$3)^2 + ($2-$4)^2); if (d > worst) worst = d; n++ }
  END { printf "points=%d worst=%.2f px\n", n, worst; exit !(n == 30 && worst <= 3) }' || { echo "FAIL: auto-placed points are off"; exit 1; }
echo "PASS: auto-place"
