#!/usr/bin/env bash
# End-to-end tests of the mien CLI on the bundled assets. One case per CTest test:
#   cli_cases.sh CASE     (env: MIEN, IMGDIFF, MIEN_ASSETS, SHARED_DATA = the repository's data/)
# A case prints what it checks; it fails with a message naming the failed check.
# Exit 77 = skipped (CTest SKIP_RETURN_CODE), with "SKIPPED: reason" printed.
set -u
case_name=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/mien-cli-$case_name.XXXXXX")
trap 'rm -rf "$work"' EXIT
# The bundled default face (mien/defaults.h): a 675x675 London photo.
face="$MIEN_ASSETS/faces/london_011.jpg"
fcp="$MIEN_ASSETS/faces/london_011.fcp.json"
size=675

fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
# expect CODE CMD...: runs CMD, checks its exit code, keeps stdout+stderr in $out
expect() {
  local want=$1; shift
  out=$("$@" 2>&1); local got=$?
  echo "\$ ${*##*/} -> exit $got"
  [ "$got" -eq "$want" ] || fail "expected exit $want, got $got from: $*"$'\n'"$out"
}
contains() { grep -qiF -- "$1" <<<"$out" || fail "output lacks '$1':"$'\n'"$out"; }

case "$case_name" in
help)
  expect 0 "$MIEN" --help; contains "synth"; contains "warp"; contains "train"
  contains "--window-size"; contains "--exec"  # the desktop app's own flags, too
  expect 0 "$MIEN" synth --help; contains "122 triangles"
  expect 0 "$MIEN" --version; contains "mien "
  for c in synth warp train convert detect overlay eval sheet batch animate; do
    expect 0 "$MIEN" "$c" --help; contains "usage: mien $c"
  done ;;
usage_errors)
  expect 2 "$MIEN" synth; contains "--output"
  expect 2 "$MIEN" synth --bogus -o "$work/x.png"; contains "unknown option"
  expect 2 "$MIEN" synth --emotion joy=1 -o "$work/x.png"; contains "unknown emotion 'joy'"
  expect 2 "$MIEN" synth --emotion happy=abc -o "$work/x.png"; contains "expected a number"
  expect 2 "$MIEN" synth --backend vulkan -o "$work/x.png"; contains "'cpu' or 'gl'"
  expect 2 "$MIEN" synth --emotion happy=1e10 -o "$work/x.png"; contains "outside [0, 1]"
  expect 2 "$MIEN" synth --emotion happy=1,happy=0.5 -o "$work/x.png"; contains "given twice"
  expect 2 "$MIEN" synth --emotion happy=0x1 -o "$work/x.png"; contains "expected a number"
  expect 2 "$MIEN" synth --emotion happy=1, -o "$work/x.png"; contains "empty entry"
  expect 2 "$MIEN" synth -o "$work/x.jpg"; contains "expected a .png file"
  expect 2 "$MIEN" synth --emotion happy=1 -o "$work/x.png" --points-out "$work/p.txt"; contains "unknown point format"
  expect 2 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind additive --sigma-plot "$work/s.png" -o "$work/m.json"
  contains "no sigma to search"
  expect 2 "$MIEN" warp --image "$face" -o "$work/x.png"; contains "--from"
  expect 2 "$MIEN" nonsense; contains "unknown command"
  [ ! -e "$work/x.png" ] || fail "a usage error left an output file" ;;
neutral_is_exact)
  # All sliders at zero must give back the input photo exactly, on both backends.
  expect 0 "$MIEN" synth -o "$work/neutral.png"
  expect 0 "$IMGDIFF" "$face" "$work/neutral.png" --max-diff 0; echo "$out"
  expect 0 "$MIEN" synth --emotion happy=0,sad=0 --backend gl -o "$work/neutral_gl.png"
  expect 0 "$IMGDIFF" "$face" "$work/neutral_gl.png" --max-diff 0; echo "$out" ;;
happy_moves_mouth)
  expect 0 "$MIEN" synth --emotion happy=1 -o "$work/happy.png" --points-out "$work/happy.json"
  # The mouth region changes visibly ...
  expect 0 "$IMGDIFF" "$face" "$work/happy.png" --around "$fcp" --points 18-29 --pad 4 --min-mean-diff 2; echo "$out"
  # ... the image corners do not change at all (the mesh anchors hold them).
  e=$((size - 40))
  for r in 0,0,40,40 $e,0,$size,40 0,$e,40,$size $e,$e,$size,$size; do
    expect 0 "$IMGDIFF" "$face" "$work/happy.png" --region $r --max-diff 0
  done
  # The mouth corners (FCP 18 and 22: lines 22 and 26 of a .pts) went up, i.e. their
  # y (pointing down) shrank by more than half a pixel.
  expect 0 "$MIEN" convert "$fcp" "$work/neutral.pts"
  expect 0 "$MIEN" convert "$work/happy.json" "$work/happy.pts"
  for line in 22 26; do
    n=$(awk -v l=$line 'NR==l {print $2}' "$work/neutral.pts"); h=$(awk -v l=$line 'NR==l {print $2}' "$work/happy.pts")
    awk -v n="$n" -v h="$h" 'BEGIN { exit !(h < n - 0.5) }' || fail "mouth corner on line $line did not rise: $n -> $h"
  done ;;
gl_matches_cpu)
  expect 0 "$MIEN" synth --emotion happy=0.7,surprised=0.5 --backend cpu -o "$work/cpu.png"
  expect 0 "$MIEN" synth --emotion happy=0.7,surprised=0.5 --backend gl -o "$work/gl.png"
  grep -q "warning" <<<"$out" && skip "no GL here: $out"
  expect 0 "$IMGDIFF" "$work/cpu.png" "$work/gl.png" --max-diff 2; echo "$out" ;;
gl_errors)
  # GL that fails is an error, never a silent fallback: a copy of the shaders with a
  # syntax error in warp.frag makes --backend gl exit 1 naming that file, with the
  # compiler's log, and leaves no output.
  expect 0 "$MIEN" synth --emotion happy=1 --backend gl -o "$work/gl.png"
  grep -q "warning" <<<"$out" && skip "no GL here: $out"
  mkdir "$work/shaders" && cp "$MIEN_SHADERS"/* "$work/shaders/"
  printf '#version 330 core\nout vec4 o_colour;\nvoid main() { o_colour = vec4(1.0) + ; }\n' > "$work/shaders/warp.frag"
  expect 1 env MIEN_SHADERS="$work/shaders" "$MIEN" synth --emotion happy=1 --backend gl -o "$work/broken.png"
  contains "$work/shaders/warp.frag"; contains "failed to compile"; contains "syntax error"
  grep -qi "warning" <<<"$out" && fail "a broken shader fell back to the CPU:"$'\n'"$out"
  [ ! -e "$work/broken.png" ] || fail "a failed GL run left an output file"
  # No GL to be had (MIEN_NO_GL acts out such a machine): a warning, then the CPU
  # warper's image, identical to --backend cpu.
  expect 0 env MIEN_NO_GL=1 "$MIEN" synth --emotion happy=1 --backend gl -o "$work/nogl.png"
  contains "warning: GL backend unavailable"; contains "MIEN_NO_GL is set"
  expect 0 "$MIEN" synth --emotion happy=1 --backend cpu -o "$work/cpu.png"
  expect 0 "$IMGDIFF" "$work/cpu.png" "$work/nogl.png" --max-diff 0; echo "$out" ;;
smooth_warp)
  # --warp picks the warp of synth and sheet; at rest the smooth warp is exact too.
  expect 2 "$MIEN" synth --warp bilinear -o "$work/x.png"; contains "--warp"; contains "triangles or smooth"
  expect 0 "$MIEN" synth --warp smooth -o "$work/neutral.png"
  expect 0 "$IMGDIFF" "$face" "$work/neutral.png" --max-diff 0; echo "$out"
  expect 0 "$MIEN" synth --warp smooth --emotion surprised=1 -o "$work/smooth.png"
  expect 0 "$MIEN" synth --warp triangles --emotion surprised=1 -o "$work/triangles.png"
  expect 0 "$IMGDIFF" "$face" "$work/smooth.png" --around "$fcp" --points 18-29 --pad 4 --min-mean-diff 2; echo "$out"
  expect 1 "$IMGDIFF" "$work/smooth.png" "$work/triangles.png" --max-diff 0; echo "$out"
  # Outside the face nothing moves: the image corners are the photo's, bit for bit.
  e=$((size - 40))
  for r in 0,0,40,40 $e,0,$size,40 0,$e,40,$size $e,$e,$size,$size; do
    expect 0 "$IMGDIFF" "$face" "$work/smooth.png" --region $r --max-diff 0
  done
  expect 0 "$MIEN" sheet --warp smooth -o "$work/sheet.png"
  [ -s "$work/sheet.png" ] || fail "no smooth sheet written"
  # batch and animate take --warp too, and render exactly what synth renders.
  mkdir -p "$work/faces"; cp "$face" "$fcp" "$work/faces/"
  expect 0 "$MIEN" batch --faces "$work/faces" --emotions 'surprised=1' --warp smooth --out "$work/b" --progress none
  stem=$(basename "$face"); stem=${stem%.*}
  expect 0 "$IMGDIFF" "$work/smooth.png" "$work/b/${stem}_surprised1.png" --max-diff 0; echo "$out"
  expect 0 "$MIEN" animate --emotion surprised=1 --frames 3 --warp smooth -o "$work/frames" --progress none
  expect 0 "$IMGDIFF" "$work/smooth.png" "$work/frames/frame_002.png" --max-diff 0; echo "$out"
  expect 2 "$MIEN" batch --faces "$work/faces" --emotions 'happy=1' --warp mesh --out "$work/b"; contains "--warp"
  expect 2 "$MIEN" animate --emotion happy=1 --warp mesh -o "$work/frames"; contains "--warp"
  expect 0 "$MIEN" synth --warp smooth --emotion happy=0.7,surprised=0.5 --backend gl -o "$work/gl.png"
  if grep -q "warning" <<<"$out"; then
    echo "note: no GL here, the smooth CPU/GPU comparison was not run"
  else
    expect 0 "$MIEN" synth --warp smooth --emotion happy=0.7,surprised=0.5 -o "$work/cpu.png"
    expect 0 "$IMGDIFF" "$work/cpu.png" "$work/gl.png" --max-diff 2; echo "$out"
  fi ;;
expression_texture)
  # The folds drawn over the warp (expression_texture.h): --no-texture leaves them out;
  # with them angry darkens the brows' and eyes' box (FCP 4-14: the frown between the
  # brows, the shaded upper lids) on top of the warp, nothing outside the face changes,
  # the neutral face stays exact, and the GPU draws them as the CPU does.
  expect 0 "$MIEN" synth --emotion angry=1 -o "$work/angry.png"
  expect 0 "$MIEN" synth --emotion angry=1 --no-texture -o "$work/plain.png"
  expect 1 "$IMGDIFF" "$work/angry.png" "$work/plain.png" --max-diff 0; echo "$out"
  expect 0 "$IMGDIFF" "$work/plain.png" "$work/angry.png" --around "$fcp" --points 4-14 --pad 0 --min-mean-diff 2; echo "$out"
  expect 0 "$IMGDIFF" "$work/plain.png" "$work/angry.png" --region 0,0,60,60 --max-diff 0
  expect 0 "$MIEN" synth -o "$work/neutral.png"
  expect 0 "$IMGDIFF" "$face" "$work/neutral.png" --max-diff 0; echo "$out"
  expect 0 "$MIEN" sheet --no-texture -o "$work/sheet.png"
  [ -s "$work/sheet.png" ] || fail "no sheet written with --no-texture"
  expect 0 "$MIEN" synth --emotion angry=1 --backend gl -o "$work/gl.png"
  if grep -q "warning" <<<"$out"; then
    echo "note: no GL here, the texture's CPU/GPU comparison was not run"
  else
    expect 0 "$IMGDIFF" "$work/angry.png" "$work/gl.png" --max-diff 2; echo "$out"
  fi ;;
bad_input)
  expect 1 "$MIEN" synth --face "$work/missing.png" --fcp "$fcp" -o "$work/out.png"; contains "missing.png"
  head -c 200 "$face" > "$work/truncated.png"
  expect 1 "$MIEN" synth --face "$work/truncated.png" --fcp "$fcp" -o "$work/out.png"; contains "truncated.png"
  echo "not an image" > "$work/corrupt.jpg"
  expect 1 "$MIEN" synth --face "$work/corrupt.jpg" --fcp "$fcp" -o "$work/out.png"; contains "corrupt.jpg"
  head -c 300 "$fcp" > "$work/truncated.json"
  expect 1 "$MIEN" synth --face "$face" --fcp "$work/truncated.json" -o "$work/out.png"; contains "truncated.json"
  expect 1 "$MIEN" synth --model "$work/missing-model.json" -o "$work/out.png"; contains "missing-model.json"
  [ ! -e "$work/out.png" ] || fail "a failed synth left an output file"
  expect 1 "$MIEN" synth --emotion happy=1 -o "$work/out.png" --points-out "$work/no-such-dir/p.pts"
  [ ! -e "$work/out.png" ] || fail "a synth whose --points-out failed left its PNG"
  convert_out=$("$MIEN" convert "$fcp" "$work/dup.pts")
  awk 'NR==5 { print "   181.000 188.000"; next } NR==4 { print "   181.000 188.000"; next } { print }' "$work/dup.pts" > "$work/dup2.pts"
  expect 1 "$MIEN" warp --image "$face" --from "$work/dup2.pts" --to "$work/dup.pts" -o "$work/out.png"; contains "coincide"
  # The last good file survives a failed run.
  expect 0 "$MIEN" synth -o "$work/good.png"
  sum=$(md5sum < "$work/good.png")
  expect 1 "$MIEN" synth --face "$work/corrupt.jpg" --fcp "$fcp" -o "$work/good.png"
  [ "$(md5sum < "$work/good.png")" = "$sum" ] || fail "the previous output was damaged by a failed run"
  ls "$work" | grep -q '\.tmp' && fail "a temporary file was left behind: $(ls "$work")"
  true ;;
warp_repeat)
  expect 0 "$MIEN" convert "$fcp" "$work/a.pts"
  # Move the mouth corners (FCP 18, 22) 6 px up: lines 3+19 and 3+23 of the .pts.
  awk 'NR==22 || NR==26 { $2 = $2 - 6 } { print }' "$work/a.pts" > "$work/b.pts"
  expect 0 "$MIEN" warp --image "$face" --from "$work/a.pts" --to "$work/b.pts" --repeat 3 -o "$work/w.png"
  contains "warp_ms="
  expect 0 "$IMGDIFF" "$face" "$work/w.png" --region 0,0,40,40 --max-diff 0
  expect 0 "$MIEN" warp --image "$face" --from "$work/a.pts" --to "$work/a.pts" -o "$work/same.png"
  expect 0 "$IMGDIFF" "$face" "$work/same.png" --max-diff 0
  head -n 20 "$work/b.pts" > "$work/short.pts"
  expect 1 "$MIEN" warp --image "$face" --from "$work/a.pts" --to "$work/short.pts" -o "$work/x.png"; contains "short.pts" ;;
convert_round_trip)
  expect 0 "$MIEN" convert "$fcp" "$work/a.pts"
  expect 0 "$MIEN" convert "$work/a.pts" "$work/b.json"
  expect 0 "$MIEN" convert "$work/b.json" "$work/c.pts"
  cmp -s "$work/a.pts" "$work/c.pts" || fail "json -> pts -> json -> pts is not stable"
  expect 0 "$MIEN" convert "$work/a.pts" "$work/a.tem"
  expect 0 "$MIEN" convert "$work/a.tem" "$work/d.pts"
  cmp -s "$work/a.pts" "$work/d.pts" || fail "pts -> tem -> pts is not stable"
  expect 2 "$MIEN" convert "$work/a.pts" "$work/a.txt"; contains "unknown format"
  # The London set is in the repository (data/london): its FRL-189 templates convert.
  expect 0 "$MIEN" convert "$SHARED_DATA/london/tem/001_neutral.tem" "$work/001.json"; contains "30 points" ;;
train_models)
  expect 0 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind rbn1 --sigma 0.5 -o "$work/rbn1.json"
  contains "sigma"; contains "condition"
  expect 0 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind rbn2 -o "$work/rbn2.json"
  expect 0 "$MIEN" synth --model "$work/rbn1.json" --emotion happy=0.8 -o "$work/h.png"
  expect 2 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind rbn7 -o "$work/x.json"
  expect 1 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind rbn2 --sigma -1 -o "$work/x.json"
  echo '{"format": "mien-trainingset", "version": 1, "subjects": [' > "$work/bad.json"
  expect 1 "$MIEN" train "$work/bad.json" --kind rbn2 -o "$work/x.json"; contains "bad.json"
  [ ! -e "$work/x.json" ] || fail "a failed training left a model file" ;;
train_progress)
  # A large set (2,100 samples): mien train reports its progress (lines in a pipe, asked
  # for or after a second), on every core or as many threads as asked.
  awk 'BEGIN { srand(7); printf "{\"format\": \"mien-trainingset\", \"version\": 1, \"subjects\": [], \"samples\": [";
    for (i = 0; i < 2100; i++) {
      printf "%s{\"origin\": \"authored\", \"emotion\": [", (i ? "," : "");
      for (e = 0; e < 6; e++) { x[e] = rand(); printf "%s%.6f", (e ? "," : ""), x[e] }
      printf "], \"displacement\": [";
      for (k = 0; k < 60; k++) printf "%s%.6f", (k ? "," : ""), 0.05 * sin(1 + 0.3 * k + 2 * x[k % 6]) * x[int(k / 6) % 6];
      printf "]}" }
    print "]}" }' > "$work/large.json"
  expect 0 "$MIEN" train "$work/large.json" --kind rbn1 --sigma 0.15 --progress lines -o "$work/m.json"
  contains "mien train:   0% preparing samples"; contains "% training ("; contains "mien train: 100% done"
  contains "2101 samples)"; contains "cond_1(A) ~"; contains "an estimate"
  [ "$(grep -c '^mien train: ' <<<"$out")" -le 40 ] || fail "too many progress lines"
  expect 0 "$MIEN" train "$work/large.json" --kind rbn1 --sigma 0.15 --progress none --threads 1 -o "$work/m1.json"
  grep -q '^mien train: ' <<<"$out" && fail "--progress none printed progress"
  expect 0 "$MIEN" synth --model "$work/m1.json" --emotion happy=0.5 -o "$work/h.png"
  # The small bundled set: nothing extra by default (a pipe, well under a second).
  expect 0 "$MIEN" train "$MIEN_ASSETS/training/default.json" --kind rbn1 --sigma 0.5 -o "$work/small.json"
  grep -q '^mien train: ' <<<"$out" && fail "a millisecond training printed progress lines"
  contains "cond_2(A) ="
  expect 2 "$MIEN" train "$work/large.json" --kind rbn1 --threads -1 -o "$work/x.json"; contains "--threads"
  expect 2 "$MIEN" train "$work/large.json" --kind rbn1 --progress loud -o "$work/x.json"; contains "--progress" ;;
detect_bundled)
  expect 0 "$MIEN" detect "$face" -o "$work/auto.json"
  grep -q "not available" <<<"$out" && skip "built without dlib"
  expect 0 "$MIEN" overlay --face "$face" --fcp "$work/auto.json" -o "$work/overlay.png"
  [ -s "$work/overlay.png" ] || fail "no overlay written" ;;
sheet_and_eval)
  expect 0 "$MIEN" sheet -o "$work/sheet.png"
  [ -s "$work/sheet.png" ] || fail "no sheet written"
  expect 1 "$MIEN" sheet --model "$work/none.json" -o "$work/sheet2.png"; contains "none.json"
  expect 1 "$MIEN" eval --data "$work/no-such-set"; contains "no-such-set"
  expect 0 "$MIEN" eval --data "$SHARED_DATA/london" --folds 5 --predictors none,paper
  contains "predictor=none subjects=69"; contains "predictor=paper subjects=69"
  # No arguments: the bundled London set, 10 folds, and exactly the table of
  # docs/evaluation.md section 1 (every figure and the paired counts, row by row).
  expect 0 "$MIEN" eval
  contains "10-fold cross-validation by subject: 69 subjects"
  OUT="$out" python3 - "$MIEN_ASSETS/../docs/evaluation.md" <<'PY' || fail "mien eval does not print the table of docs/evaluation.md"
import os, re, sys
printed, paired = {}, {}
for line in os.environ["OUT"].splitlines():
    m = re.match(r"\| (\S+) +\| +(\d+) \|" + r" +([\d.]+) \|" * 6, line)
    if m: printed[m.group(1)] = m.groups()[1:]
    m = re.match(r"  (\S+) +better for +(\d+), worse for +(\d+), tied +(\d+)", line)
    if m: paired[m.group(1)] = m.groups()[1:]
doc, section = {}, None
for line in open(sys.argv[1]):
    if line.startswith("## "): section = line.split()[1]
    if section != "1.": continue
    m = re.match(r"\| `(\S+)` \| (\d+) \|" + r" ([\d.]+) \|" * 6 + r" (.*) \|$", line)
    if m: doc.setdefault(m.group(1), m.groups()[1:])  # the first table: section 1
bad = []
for name, row in doc.items():
    if name not in printed: bad.append(f"{name}: in the doc, not printed"); continue
    if tuple(row[:7]) != printed[name]: bad.append(f"{name}: doc {row[:7]} printed {printed[name]}")
    if name in paired:
        b, w, t = paired[name]
        if row[7] != f"{b} (worse {w}, tied {t})": bad.append(f"{name}: doc '{row[7]}' printed {paired[name]}")
for name in printed:
    if name not in doc: bad.append(f"{name}: printed, not in the doc")
print("\n".join(bad) if bad else f"doc table matches: {len(doc)} predictors")
sys.exit(1 if bad else 0)
PY
  ;;
auto_place)
  # A London photo with no annotation: synth places the FCPs with dlib and says so.
  "$MIEN" detect "$face" -o "$work/probe.json" >/dev/null 2>&1 || skip "automatic landmarks unavailable (built without dlib?)"
  london="$SHARED_DATA/london/images/001_neutral.jpg"
  expect 0 "$MIEN" synth --face "$london" --emotion happy=1 -o "$work/out.png"
  contains "placed the 30 FCPs automatically (dlib)"; contains "face 1 of 1"
  [ -s "$work/out.png" ] || fail "no PNG written"
  # The mouth moved, around the points dlib placed; the corners of the photo did not.
  expect 0 "$MIEN" detect "$london" -o "$work/001.json"
  expect 0 "$IMGDIFF" "$london" "$work/out.png" --around "$work/001.json" --points 18-29 --pad 4 --min-mean-diff 2
  expect 0 "$IMGDIFF" "$london" "$work/out.png" --region 0,0,40,40 --max-diff 1
  # The same points as `detect` gives: synth with them is the same image, bit for bit.
  expect 0 "$MIEN" synth --face "$london" --fcp "$work/001.json" --emotion happy=1 -o "$work/out2.png"
  expect 0 "$IMGDIFF" "$work/out.png" "$work/out2.png" --max-diff 0
  expect 0 "$MIEN" overlay --face "$london" -o "$work/overlay.png"; contains "placed the 30 FCPs automatically"
  # An annotation saved beside the photo (the app's, a hand-corrected one) is what --face
  # alone uses, as in the app and `mien batch`; `--fcp auto` still asks dlib.
  mkdir -p "$work/saved" && cp "$london" "$work/saved/001_neutral.jpg"
  python3 - "$work/001.json" "$work/saved/001_neutral.fcp.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))
a["points"][18][0] -= 6  # a hand correction: the left mouth corner 6 px further out
a["image"] = "001_neutral.jpg"
json.dump(a, open(sys.argv[2], "w"))
PY
  expect 0 "$MIEN" synth --face "$work/saved/001_neutral.jpg" --emotion happy=1 -o "$work/beside.png"
  contains "001_neutral.fcp.json (beside the photo"
  expect 0 "$MIEN" synth --face "$work/saved/001_neutral.jpg" --fcp "$work/saved/001_neutral.fcp.json" \
    --emotion happy=1 -o "$work/beside2.png"
  expect 0 "$IMGDIFF" "$work/beside.png" "$work/beside2.png" --max-diff 0
  expect 1 "$IMGDIFF" "$work/beside.png" "$work/out.png" --max-diff 0
  expect 0 "$MIEN" synth --face "$work/saved/001_neutral.jpg" --fcp auto --emotion happy=1 -o "$work/auto.png"
  contains "placed the 30 FCPs automatically (dlib)"
  expect 0 "$IMGDIFF" "$work/auto.png" "$work/out.png" --max-diff 0
  expect 2 "$MIEN" synth --fcp auto -o "$work/x.png"; contains "give it with --face"
  # No face: a flat grey picture is refused, naming the photo.
  convert -size 300x300 xc:gray50 "$work/blank.png" 2>/dev/null || skip "ImageMagick convert absent"
  expect 1 "$MIEN" synth --face "$work/blank.png" --emotion happy=1 -o "$work/blank_out.png"
  contains "blank.png: no face found"
  [ ! -e "$work/blank_out.png" ] || fail "a refused synth left an output"
  # Several faces: refused unless --face-index picks one (0 = the largest).
  convert "$london" \( "$SHARED_DATA/london/images/002_neutral.jpg" -resize 80% \) -background gray50 +append "$work/two.png"
  expect 1 "$MIEN" synth --face "$work/two.png" --emotion happy=1 -o "$work/two_out.png"
  contains "2 faces found"; contains "--face-index"
  expect 0 "$MIEN" synth --face "$work/two.png" --face-index 1 --emotion happy=1 -o "$work/two_out.png"
  contains "face 2 of 2"
  expect 1 "$MIEN" synth --face "$work/two.png" --face-index 2 -o "$work/two_out.png"; contains "only 2 face(s)"
  expect 2 "$MIEN" synth --face "$london" --fcp "$work/001.json" --face-index 0 -o "$work/x.png"; contains "leave it out"
  ;;
batch_many)
  # 20 London faces x 6 emotions from a CSV manifest (FCPs from the set's dlib rows),
  # plus one corrupt photo: 120 written, 1 error row, exit 1, a progress bar on a terminal.
  mkdir -p "$work/ann" "$work/out"
  awk -F, -v dir="$work/ann" 'NR > 1 && $2 == "neutral" && $3 == "dlib" && n < 20 {
      f = dir "/" $1 ".pts"; print "version: 1\nn_points: 30\n{" > f
      for (i = 4; i < 64; i += 2) print $i, $(i+1) > f
      print "}" > f; close(f); n++ }' "$SHARED_DATA/london/fcp30.csv"
  [ "$(ls "$work/ann" | wc -l)" -eq 20 ] || fail "expected 20 annotations from fcp30.csv"
  echo "face,annotation,emotion,output" > "$work/m.csv"
  for a in "$work"/ann/*.pts; do
    id=$(basename "$a" .pts)
    for e in happy sad angry fear surprised disgusted; do
      echo "$SHARED_DATA/london/images/${id}_neutral.jpg,ann/$id.pts,$e=1,out/${id}_$e.png" >> "$work/m.csv"
    done
  done
  head -c 5000 "$SHARED_DATA/london/images/001_neutral.jpg" > "$work/corrupt.jpg"
  echo "corrupt.jpg,ann/001.pts,happy=1,out/corrupt_happy.png" >> "$work/m.csv"
  command -v script >/dev/null || skip "script (util-linux) absent: no terminal to show the bar on"
  # script(1) gives the batch a terminal, so --progress auto draws the bar.
  out=$(script -qec "'$MIEN' batch '$work/m.csv' --jobs 2" /dev/null 2>&1); got=$?
  echo "\$ mien batch m.csv (on a pty) -> exit $got"
  [ "$got" -eq 1 ] || fail "expected exit 1 (one failed row), got $got:"$'\n'"$out"
  contains "[##############################] 121/121 100%"; contains "faces/s"
  contains "corrupt.jpg"; contains "batch: 120 of 121 written, 1 failed, 21 face(s)"
  grep -q $'\r' <<<"$out" || fail "no carriage return: the bar was not redrawn in place"
  [ "$(ls "$work/out" | grep -c '\.png$')" -eq 120 ] || fail "expected 120 PNGs, got $(ls "$work/out" | wc -l)"
  [ ! -e "$work/out/corrupt_happy.png" ] || fail "the corrupt row left an output"
  ls -a "$work/out" | grep -q 'tmp' && fail "a temporary file was left: $(ls -a "$work/out" | grep tmp)"
  # The rows are the pipeline's: row 001 x happy equals `mien synth` with the same points.
  expect 0 "$MIEN" synth --face "$SHARED_DATA/london/images/001_neutral.jpg" --fcp "$work/ann/001.pts" --emotion happy=1 -o "$work/synth.png"
  expect 0 "$IMGDIFF" "$work/synth.png" "$work/out/001_happy.png" --max-diff 0
  # Without a terminal: plain lines, one per row, and the same summary.
  rm -rf "$work/out"
  expect 1 "$MIEN" batch "$work/m.csv"
  contains "[121/121]"; contains "error: m.csv line 122"; contains "120 of 121 written"
  grep -q $'\r' <<<"$out" && fail "a carriage return in plain-line progress"
  true ;;
batch_folder)
  # A folder of faces x a list of emotions: FCPs beside a photo are used, the others
  # are placed by dlib; a bad usage is refused before any work.
  "$MIEN" detect "$face" -o "$work/probe.json" >/dev/null 2>&1 || skip "automatic landmarks unavailable"
  mkdir -p "$work/faces"
  cp "$face" "$fcp" "$work/faces/"
  cp "$SHARED_DATA/london/images/004_neutral.jpg" "$SHARED_DATA/london/images/006_neutral.jpg" "$work/faces/"
  expect 0 "$MIEN" batch --faces "$work/faces" --emotions 'happy=1;sad=0.5,fear=0.5;neutral' --out "$work/o" --progress lines
  contains "9 of 9 written, 0 failed, 3 face(s)"
  stem=$(basename "$face"); stem=${stem%.*}
  for f in ${stem}_happy1 ${stem}_sad0.5_fear0.5 ${stem}_neutral 004_neutral_happy1 006_neutral_neutral; do
    [ -s "$work/o/$f.png" ] || fail "missing $f.png: $(ls "$work/o")"
  done
  expect 0 "$IMGDIFF" "$face" "$work/o/${stem}_neutral.png" --max-diff 0
  expect 2 "$MIEN" batch --faces "$work/faces" --out "$work/o"; contains "--emotions"
  expect 2 "$MIEN" batch; contains "nothing to do"
  expect 2 "$MIEN" batch --faces "$work/faces" --emotions 'joy=1' --out "$work/o"; contains "joy"
  expect 1 "$MIEN" batch --faces "$work/no-such" --emotions happy=1 --out "$work/o"; contains "no-such"
  echo "face,mood,output" > "$work/bad.csv"
  expect 1 "$MIEN" batch "$work/bad.csv"; contains "bad.csv: line 1: unknown column 'mood'" ;;
animate)
  # 25 frames from neutral to happy: PNG frames need no ffmpeg; the first is the photo,
  # the last is `mien synth --emotion happy=1`, exactly.
  expect 0 "$MIEN" animate --emotion happy=1 --frames 25 -o "$work/frames"
  [ "$(ls "$work/frames" | grep -c '^frame_0[0-9][0-9]\.png$')" -eq 25 ] || fail "expected 25 frames: $(ls "$work/frames")"
  expect 0 "$MIEN" synth --emotion happy=1 -o "$work/happy.png"
  expect 0 "$IMGDIFF" "$face" "$work/frames/frame_000.png" --max-diff 0
  expect 0 "$IMGDIFF" "$work/happy.png" "$work/frames/frame_024.png" --max-diff 0
  expect 2 "$MIEN" animate --emotion happy=1 --to sad=1 -o "$work/x.gif"; contains "exactly one of"
  expect 2 "$MIEN" animate --emotion happy=1 --easing bounce -o "$work/x.gif"; contains "ease-in-out"
  expect 2 "$MIEN" animate --emotion happy=1 -o "$work/x.avi"; contains "expected a .gif, a .mp4"
  # Without ffmpeg: a clear message, nothing written.
  expect 1 env MIEN_FFMPEG=/nonexistent/ffmpeg "$MIEN" animate --emotion happy=1 -o "$work/none.mp4"
  contains "ffmpeg is not installed"
  [ ! -e "$work/none.mp4" ] || fail "an MP4 was written without ffmpeg"
  command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null || skip "ffmpeg absent: GIF and MP4 not tested"
  frames_of() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
  expect 0 "$MIEN" animate --path 'neutral;happy=1;surprised=0.8' --frames 25 --fps 25 --easing ease-in-out -o "$work/a.mp4"
  mp4_said=$out
  [ "$(frames_of "$work/a.mp4")" = 25 ] || fail "the MP4 has $(frames_of "$work/a.mp4") frames, not 25"
  # H.264 wants even sides: the bundled face's, rounded down to even.
  sides=$("$MIEN" synth -o "$work/n.png" --json 2>/dev/null | python3 -c 'import json,sys; d=json.load(sys.stdin); print(f"{d[\"width\"]//2*2},{d[\"height\"]//2*2}")')
  ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 "$work/a.mp4" | grep -q "h264,$sides" \
    || fail "not a $sides H.264 stream: $(ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 "$work/a.mp4")"
  grep -qF "${sides/,/x}" <<<"$mp4_said" || fail "mien animate did not say the MP4's size ${sides/,/x}: $mp4_said"
  grep -q "frame_0" <<<"$mp4_said" && fail "mien animate named temporary frame files for a video: $mp4_said"
  expect 0 "$MIEN" animate --from sad=1 --to happy=1 --frames 25 -o "$work/a.gif"
  [ "$(frames_of "$work/a.gif")" = 25 ] || fail "the GIF has $(frames_of "$work/a.gif") frames, not 25"
  ls -a "$work" | grep -q 'tmp' && fail "a temporary file was left: $(ls -a "$work")"
  true ;;
json_output)
  # --json prints one JSON document on stdout (messages stay on stderr) for scripts.
  parse() { python3 -c 'import json,sys; d=json.load(sys.stdin); exec(sys.argv[1])' "$1"; }
  json=$("$MIEN" synth --emotion happy=1 -o "$work/h.png" --json 2>/dev/null) || fail "synth --json failed"
  parse 'assert d["command"]=="synth" and d["width"]>0 and d["height"]>0 and d["emotion"]["happy"]==1 and len(d["points"])==30, d' <<<"$json" \
    || fail "synth --json: $json"
  json=$("$MIEN" eval --folds 5 --predictors none,paper --json 2>/dev/null) || fail "eval --json failed"
  parse 'p={x["name"]:x for x in d["predictors"]}; assert d["subjects"]==69 and abs(p["none"]["mouth"]-0.1212)<6e-5 and p["none"]["paired_with_paper"]["worse"]>0, d' <<<"$json" \
    || fail "eval --json: $json"
  if "$MIEN" detect "$face" -o "$work/probe.json" >/dev/null 2>&1; then
    json=$("$MIEN" detect "$face" --json 2>/dev/null) || fail "detect --json failed"
    parse 'assert d["placement"]["faces_found"]==1 and len(d["fcp30"])==30 and len(d["ibug68"])==68 and d["output"] is None, d' <<<"$json" \
      || fail "detect --json: $json"
  else
    echo "note: built without dlib, detect --json not run"
  fi
  mkdir -p "$work/faces"; cp "$face" "$work/faces/a.${face##*.}"; cp "$fcp" "$work/faces/a.fcp.json"
  json=$("$MIEN" batch --faces "$work/faces" --emotions 'happy=1;sad=1' --out "$work/o" --json 2>/dev/null) || fail "batch --json failed"
  parse 'assert d["written"]==2 and d["failed"]==0 and d["rows"][1]["output"].endswith("a_sad1.png") and d["rows"][0]["fcp_source"]=="file" and d["faces_per_second"]>0, d' <<<"$json" \
    || fail "batch --json: $json"
  json=$("$MIEN" animate --emotion happy=1 --frames 3 -o "$work/f" --json 2>/dev/null) || fail "animate --json failed"
  parse 'assert d["frames"]==3 and d["frame_emotions"][1]["happy"]==0.5, d' <<<"$json" || fail "animate --json: $json"
  ;;
teach_steps)
  # The Teach view headless (OSMesa): the network step of RBN1, a 1280x800 PNG, and
  # a figure that depends on the model (RBN1's network step differs from additive's).
  expect 0 "$MIEN" teach --step 3 --model "$MIEN_ASSETS/models/rbn1.json" -o "$work/s3.png"; contains "Network"
  size=$(od -An -tu1 -j16 -N8 "$work/s3.png" | awk '{print $3*256+$4 "x" $7*256+$8}')
  [ "$size" = "1280x800" ] || fail "step 3 PNG is $size, expected 1280x800"
  expect 0 "$MIEN" teach --step 3 --model "$MIEN_ASSETS/models/additive.json" -o "$work/s3a.png"
  expect 1 "$IMGDIFF" "$work/s3.png" "$work/s3a.png" --max-diff 0
  expect 0 "$MIEN" teach --step 6 --size 640x400 -o "$work/s6.png"
  expect 2 "$MIEN" teach --step 7 -o "$work/x.png"; contains "--step"
  expect 2 "$MIEN" teach --step 1 -o "$work/x.jpg"; contains ".png"
  expect 1 "$MIEN" teach --step 1 --model "$work/none.json" -o "$work/x.png"; contains "none.json"
  [ ! -e "$work/x.png" ] || fail "a failed teach left a PNG" ;;
outputs_never_hurt_inputs)
  # Issue 12: no failed run removes or changes a file that existed before it, and no
  # output may resolve to one of the command's inputs (symlinks and hard links too).
  cp "$face" "$work/face.png"; cp "$fcp" "$work/a.json"; cp "$fcp" "$work/b.json"
  cp "$MIEN_ASSETS/training/default.json" "$work/set.json"
  md5sum "$work/face.png" "$work/a.json" "$work/b.json" "$work/set.json" > "$work/sums"
  unchanged() { md5sum --quiet -c "$work/sums" || fail "an input changed: $1"; }
  # The deletion case of the issue: --points-out onto an existing file, PNG cannot be written.
  expect 1 "$MIEN" synth --face "$work/face.png" --fcp "$work/a.json" --points-out "$work/b.json" -o /nonexistent/o.png
  contains "/nonexistent/o.png"; unchanged "--points-out of a failed synth"
  # ... and the same file as --fcp: refused before any work.
  expect 2 "$MIEN" synth --face "$work/face.png" --fcp "$work/a.json" --points-out "$work/a.json" -o "$work/o.png"
  contains "is the same file as --fcp"; unchanged "synth --points-out onto --fcp"
  expect 2 "$MIEN" synth --face "$work/face.png" --fcp "$work/a.json" -o "$work/face.png"
  contains "is the same file as --face"
  ln -s face.png "$work/sym.png"; ln "$work/face.png" "$work/hard.png"
  expect 2 "$MIEN" synth --face "$work/face.png" --fcp "$work/a.json" -o "$work/sym.png"; contains "same file"
  expect 2 "$MIEN" synth --face "$work/face.png" --fcp "$work/a.json" -o "$work/hard.png"; contains "same file"
  expect 2 "$MIEN" overlay --face "$work/face.png" --fcp "$work/a.json" -o "$work/hard.png"; contains "same file"
  "$MIEN" convert "$work/a.json" "$work/a.pts" > /dev/null || fail "convert to .pts"
  expect 2 "$MIEN" warp --image "$work/face.png" --from "$work/a.pts" --to "$work/a.pts" -o "$work/sym.png"
  contains "same file"
  "$MIEN" convert "$work/a.json" "$work/x.tem" > /dev/null || fail "convert to .tem"
  cp "$work/x.tem" "$work/x.before"
  expect 2 "$MIEN" convert "$work/x.tem" "$work/x.tem" --fcp30; contains "same file"
  cmp -s "$work/x.tem" "$work/x.before" || fail "convert x.tem x.tem changed the file"
  expect 2 "$MIEN" train "$work/set.json" --kind rbn1 -o "$work/set.json"; contains "same file"
  unchanged "train onto its training set"
  # train --sigma-plot OLD.png with a failing model write keeps OLD.png.
  cp "$face" "$work/OLD.png"; old=$(md5sum < "$work/OLD.png")
  expect 1 "$MIEN" train "$work/set.json" --kind rbn1 --sigma auto --sigma-plot "$work/OLD.png" -o /nonexistent/m.json
  [ "$(md5sum < "$work/OLD.png")" = "$old" ] || fail "a failed train changed or removed the existing --sigma-plot"
  # Replacing an output keeps its mode and writes through a symlink.
  expect 0 "$MIEN" synth -o "$work/mine.png"; chmod 600 "$work/mine.png"; ln -s mine.png "$work/mine-link.png"
  expect 0 "$MIEN" synth --emotion happy=1 -o "$work/mine-link.png"
  [ -L "$work/mine-link.png" ] || fail "the symlink output was replaced by a plain file"
  [ "$(stat -c %a "$work/mine.png")" = 600 ] || fail "a 0600 output became $(stat -c %a "$work/mine.png")"
  # A killed writer's temporary is removed by the next write to the folder.
  dead=$(sh -c 'echo $$')  # a PID that has exited
  echo partial > "$work/.o.png.tmp-$dead-0"
  expect 0 "$MIEN" synth -o "$work/o.png"
  [ ! -e "$work/.o.png.tmp-$dead-0" ] || fail "the stale temporary of a dead writer was kept"
  ls -a "$work" | grep -q '\.tmp-' && fail "a temporary file was left behind: $(ls -a "$work")"
  unchanged "the whole case"; true ;;
hostile_files)
  # Issue 12: inputs built to crash or mislead mien are refused, naming the file.
  crashes="$MIEN_SOURCE/tests/fuzz/crashes"
  expect 1 "$MIEN" convert "$crashes/annotation_json/issue12-point-nested-70000-deep.json" "$work/o.pts"
  contains "nested deeper than 32"; contains "issue12-point-nested-70000-deep.json"
  expect 1 "$MIEN" synth --model "$crashes/model_rbn1/issue12-unclosed-brackets-5MB.json" -o "$work/o.png"
  contains "nested deeper than 32"
  expect 1 "$MIEN" synth --model "$crashes/model_rbn1/issue12-weight-1e308.json" -o "$work/o.png"; contains "weights[0][0]"
  expect 1 "$MIEN" synth --model "$crashes/model_additive/issue12-output-size-minus-1.json" -o "$work/o.png"
  contains "issue12-output-size-minus-1.json: output_size: is -1"
  expect 1 "$MIEN" train "$crashes/training_set/issue12-emotion-1e308.json" --kind rbn1 -o "$work/m.json"
  contains "samples[0].emotion[0]: is 1e+308, outside [0, 1]"
  # Two coincident FCPs: refused by synth as by warp, naming the file and the points.
  "$MIEN" convert "$fcp" "$work/a.pts" > /dev/null || fail "convert"
  awk 'NR==5 { print "   181.000 188.000"; next } NR==4 { print "   181.000 188.000"; next } { print }' "$work/a.pts" > "$work/dup.pts"
  expect 1 "$MIEN" synth --face "$face" --fcp "$work/dup.pts" -o "$work/o.png"; contains "dup.pts: points 0 and 1 coincide"
  # The face frame's points (12 and 14) on one spot: named with the file.
  awk 'NR==16 || NR==18 { print "   200.000 200.000"; next } { print }' "$work/a.pts" > "$work/frame.pts"
  expect 1 "$MIEN" synth --face "$face" --fcp "$work/frame.pts" -o "$work/o.png"; contains "frame.pts: points 12 and 14 coincide"
  printf 'version: 1\nn_points: 1\n{\n1 2\n}\n3 4\n' > "$work/trailer.pts"
  expect 1 "$MIEN" convert "$work/trailer.pts" "$work/t.json"; contains "trailer.pts: line 6: text after the '}'"
  [ ! -e "$work/o.png" ] || fail "a refused input left an output" ;;
*)
  echo "unknown case $case_name"; exit 2 ;;
esac
echo "PASS: $case_name"
