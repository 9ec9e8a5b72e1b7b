#!/bin/bash
# Measures the frame time while a slider is dragged, on the bundled face scaled to
# 1024x1024 (the README's "Measured" table: the app during a slider drag). Not a test (no timing is asserted):
# prints the app's --stats lines for the report.
#   tests/gui/frame_time_1024.sh BUILD/mien
set -euo pipefail
MIEN=${1:?usage: frame_time_1024.sh path/to/mien}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
export MIEN_ASSETS=${MIEN_ASSETS:-$ROOT/assets}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export XDG_CONFIG_HOME=$WORK/config
convert "$MIEN_ASSETS/faces/astronaut.png" -resize 1024x1024 "$WORK/face1024.png"
python3 - "$MIEN_ASSETS/faces/astronaut.fcp.json" "$WORK/face1024.fcp.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))
a["image"] = "face1024.png"
a["points"] = [[x * 2, y * 2] for x, y in a["points"]]
json.dump(a, open(sys.argv[2], "w"))
PY
cat > "$WORK/drive.sh" <<DRIVE
"$MIEN" "$WORK/face1024.png" --window-size 1280x800 --view mix --stats --no-autosave \
  --print-layout "$WORK/layout.json" > "$WORK/stats.txt" 2>&1 &
APP=\$!
sleep 4
read X Y W H < <(python3 -c "import json; print(*json.load(open('$WORK/layout.json'))['items']['mix.slider.happy'])")
Y=\$(python3 -c "print(round(\$Y + \$H / 2))"); X=\$(python3 -c "print(round(\$X + 3))")
xdotool mousemove --sync \$X \$Y mousedown 1
for round in 1 2 3; do
  for k in \$(seq 0 5 250); do xdotool mousemove \$((X + k)) \$Y; sleep 0.01; done
  for k in \$(seq 250 -5 0); do xdotool mousemove \$((X + k)) \$Y; sleep 0.01; done
done
xdotool mouseup 1
sleep 1.2
kill \$APP
DRIVE
timeout 120 xvfb-run -a -s "-screen 0 1280x800x24" bash "$WORK/drive.sh" || true
grep '^stats:' "$WORK/stats.txt"
