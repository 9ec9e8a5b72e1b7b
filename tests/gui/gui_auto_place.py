#!/usr/bin/python3
"""GUI test: the app's Auto-place (dlib) under Xvfb.

Opens a copy of the bundled photo with no annotation, runs the command the Auto-place
button runs (edit.auto-place, by script), saves, quits; the saved annotation must hold
30 points within 3 px of the bundled (dlib-made, eye-checked) one. Skipped when the
app was built without dlib. The harness is guilib.py.
"""
import math
import os
import shutil

import guilib
from guilib import fail, skip

TOLERANCE = 3.0  # px: the bundled annotation is dlib's output, corrected by eye by at most this


def inner(mien, assets):
    work = guilib.work_dir("auto")
    photo = os.path.join(work, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)
    args = [photo, "--no-autosave-prompt", "--exec", "wait 1; edit.auto-place; wait-job; wait 1; file.save; wait 1; file.quit-discard"]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets), wait_window=False) as app:
        app.quit(keys=None, timeout=120)
        log = app.log_text()
    if "not available" in log:
        skip("built without dlib")
    saved = os.path.join(work, "face.fcp.json")
    if not os.path.exists(saved):
        fail("nothing saved; log:\n" + log)
    auto = guilib.read_json(saved)["points"]
    ref = guilib.read_json(os.path.join(assets, "faces", "astronaut.fcp.json"))["points"]
    if len(auto) != 30:
        fail("auto-place saved %d points" % len(auto))
    worst = max(math.hypot(a[0] - r[0], a[1] - r[1]) for a, r in zip(auto, ref))
    print("points=%d worst=%.2f px" % (len(auto), worst))
    if worst > TOLERANCE:
        fail("auto-placed points are off by up to %.2f px" % worst)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: auto-place")


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run",))
