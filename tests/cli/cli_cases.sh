#!/usr/bin/env bash
# End-to-end tests of the mien CLI on the bundled assets. One case per CTest test:
#   cli_cases.sh CASE     (env: MIEN, IMGDIFF, MIEN_ASSETS, SHARED_DATA)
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
  expect 0 "$MIEN" --version; contains "mien "
  for c in synth warp train convert detect overlay eval sheet; do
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
  expect 0 "$MIEN" synth --warp smooth --emotion happy=0.7,surprised=0.5 --backend gl -o "$work/gl.png"
  if grep -q "warning" <<<"$out"; then
    echo "note: no GL here, the smooth CPU/GPU comparison was not run"
  else
    expect 0 "$MIEN" synth --warp smooth --emotion happy=0.7,surprised=0.5 -o "$work/cpu.png"
    expect 0 "$IMGDIFF" "$work/cpu.png" "$work/gl.png" --max-diff 2; echo "$out"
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
  if [ -d "$SHARED_DATA/london/tem" ]; then
    expect 0 "$MIEN" convert "$SHARED_DATA/london/tem/001_neutral.tem" "$work/001.json"; contains "30 points"
  else
    echo "note: data/ absent, the FRL-189 .tem case was not run"
  fi ;;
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
  if [ -f "$SHARED_DATA/london/fcp30.csv" ]; then
    expect 0 "$MIEN" eval --data "$SHARED_DATA/london" --folds 5 --predictors none,paper
    contains "predictor=none subjects=69"; contains "predictor=paper subjects=69"
  else
    echo "note: data/ absent, eval on the London set was not run"
  fi ;;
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
