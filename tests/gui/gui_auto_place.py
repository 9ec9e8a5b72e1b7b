#!/usr/bin/python3
"""GUI test: the app's Auto-place (dlib) under Xvfb, by script and by Ctrl+D.

1. Opens a copy of the bundled photo with no annotation, runs the command the
   Auto-place button runs (edit.auto-place, by script), saves, quits; the saved
   annotation must hold 30 points within 3 px of the bundled (dlib-made, eye-checked) one.
2. The same photo again, as a user: Ctrl+D with the cursor over the photo (0/30 points)
   places all 30; one is dragged 25 px away; Ctrl+D with the cursor over the side
   panel (30/30) asks before replacing them; Enter (Replace) places them again, so the dragged
   point is back; Ctrl+S saves. The
   saved points equal the first run's (the detector is deterministic) to 0.01 px.
Skipped when the app was built without dlib. The harness is guilib.py.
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
    print("auto-place by script: PASS")

    os.remove(saved)
    with guilib.GuiApp(mien, [photo, "--no-autosave-prompt", "--no-autosave"], work, tag="ctrl-d",
                       env=guilib.app_env(work, assets), window_name="face.png") as app:
        layout = app.wait("the annotate view", lambda l: l["texts"]["view"] == "annotate" and "annotate" in l["views"])
        if layout["values"]["placed"] != 0:
            fail("the photo opened with %d points" % layout["values"]["placed"])
        view = layout["views"]["annotate"]
        ox, oy = view["image_origin"]
        s = view["scale"]
        app.move(ox + 300 * s, oy + 200 * s)  # over the photo
        app.key("ctrl+d")
        layout = app.wait("Ctrl+D to place 30 points", lambda l: l["values"]["placed"] == 30, timeout=60)
        print("Ctrl+D over the photo: 30 points")
        view = layout["views"]["annotate"]
        ox, oy = view["image_origin"]
        s = view["scale"]
        p = auto[5]  # brow.R.inner, away from the others
        app.drag(ox + p[0] * s, oy + p[1] * s, ox + p[0] * s + 25, oy + p[1] * s, steps=10)
        app.wait("the drag", lambda l: l["texts"]["undo"] == "move point 5")
        x, y, w, h = layout["items"]["annotate.save"]  # a button of the side panel
        app.move(x + w / 2, y - 30)
        app.key("ctrl+d")
        # Over placed points it asks first; nothing changes until Replace.
        layout = app.wait("the question before replacing", lambda l: "modal.auto-place-replace" in l["items"])
        if layout["texts"]["undo"] != "move point 5":
            fail("Ctrl+D over placed points changed them before asking: undo '%s'" % layout["texts"]["undo"])
        # Enter answers Replace (from the window's key events: a click on a modal that is
        # still centring itself, or a press and release inside one slow frame, can miss).
        app.key("Return")
        app.wait("Ctrl+D again", lambda l: l["texts"]["undo"] == "auto-place points", timeout=60)
        app.key("ctrl+s")
        app.wait("the save", lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved))
        app.quit("ctrl+q")
    again = guilib.read_json(saved)["points"]
    if len(again) != 30:
        fail("Ctrl+D saved %d points" % len(again))
    worst = max(math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(again, auto))
    print("Ctrl+D: 30 points, max %.3f px from the scripted auto-place (the dragged one restored)" % worst)
    if worst > 0.01:
        fail("Ctrl+D's points differ from the scripted auto-place by up to %.3f px" % worst)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: auto-place")


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool"))
