#!/usr/bin/python3
"""GUI test: a folder of five London photos as a queue (issue 13, item 1).

Opens the folder, presses the side panel's "Auto-place all" button (the batch command,
queue.auto-place-all), steps through the faces with PgDn, drags one point on face 3,
and steps on to the end. Then: five annotation files beside the photos; face 3's moved
point where it was dropped (within a screen pixel, in image pixels) and every other
point of every face equal to `mien detect`'s output for that photo; the queue says
"5 of 5 done". Skipped when the app was built without dlib. Harness: guilib.py.
"""
import math
import os
import shutil

import guilib
from guilib import fail, skip

PHOTOS = ["001", "002", "004", "006", "008"]  # the first five London subjects with a neutral photo
MOVED = 18  # mouth.L.corner: the point dragged on face 3
DRAG = (14, 9)  # screen pixels


def inner(mien, assets):
    work = guilib.work_dir("queue")
    faces = os.path.join(work, "faces")
    os.makedirs(faces)
    for s in PHOTOS:
        shutil.copy(os.path.join(guilib.ROOT, "data", "london", "images", s + "_neutral.jpg"), faces)
    names = sorted(s + "_neutral" for s in PHOTOS)

    # The detector's own output, by the CLI.
    reference = {}
    for n in names:
        out = os.path.join(work, n + ".ref.json")
        r = guilib.subprocess.run([mien, "detect", os.path.join(faces, n + ".jpg"), "-o", out],
                                  stdout=guilib.subprocess.PIPE, stderr=guilib.subprocess.PIPE, text=True)
        if r.returncode != 0:
            if "not available" in r.stderr:
                skip("built without dlib")
            fail("mien detect failed on %s: %s" % (n, r.stderr))
        reference[n] = guilib.read_json(out)["points"]

    with guilib.GuiApp(mien, [faces, "--no-autosave-prompt"], work, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the queue", lambda l: l["values"]["queue.size"] == 5 and l["values"]["queue.current"] == 0)
        if layout["texts"]["queue.counter"] != "0 of 5 done":
            fail("a fresh queue says " + layout["texts"]["queue.counter"])
        app.click_item("queue.auto-place-all", layout)
        app.wait("the job to start", lambda l: l["texts"].get("job", "").startswith("Auto-place 5 faces"), timeout=10)
        layout = app.wait("five faces auto-placed", lambda l: l["values"]["queue.auto_placed"] == 5 and "job" not in l["texts"],
                          timeout=120)
        app.screenshot(os.path.join(work, "after-batch.png"), settle=0.3)
        if layout["values"]["placed"] != 30:
            fail("the open face shows %d points after the batch" % layout["values"]["placed"])
        app.mouse_away()
        for k in (1, 2):  # to face 3
            app.key("Next")
            app.wait("face %d" % (k + 1), lambda l, k=k: l["values"]["queue.current"] == k and l["values"]["placed"] == 30)
        layout = app.layout()
        view = layout["views"]["annotate"]
        (ox, oy), scale = view["image_origin"], view["scale"]
        px, py = reference[names[2]][MOVED]
        sx, sy = round(ox + px * scale), round(oy + py * scale)
        app.drag(sx, sy, sx + DRAG[0], sy + DRAG[1])
        app.wait("the drag to be an edit", lambda l: "*" in l["texts"]["title"])
        app.screenshot(os.path.join(work, "face3-moved.png"), settle=0.3)
        expected = (px + DRAG[0] / scale, py + DRAG[1] / scale)
        for k in (3, 4):
            app.key("Next")
            app.wait("face %d" % (k + 1), lambda l, k=k: l["values"]["queue.current"] == k and l["values"]["placed"] == 30)
        app.key("Next")  # at the last face: saves it and counts it
        layout = app.wait("5 of 5 done", lambda l: l["texts"]["queue.counter"] == "5 of 5 done")
        app.screenshot(os.path.join(work, "done.png"), settle=0.3)
        app.quit()

    worst_other = 0.0
    for i, n in enumerate(names):
        path = os.path.join(faces, n + ".fcp.json")
        if not os.path.exists(path):
            fail("no annotation for face %d (%s)" % (i + 1, path))
        saved = guilib.read_json(path)["points"]
        if len(saved) != 30:
            fail("%s has %d points" % (path, len(saved)))
        for j, (p, r) in enumerate(zip(saved, reference[n])):
            if i == 2 and j == MOVED:
                continue
            worst_other = max(worst_other, math.hypot(p[0] - r[0], p[1] - r[1]))
    moved = guilib.read_json(os.path.join(faces, names[2] + ".fcp.json"))["points"][MOVED]
    off = math.hypot(moved[0] - expected[0], moved[1] - expected[1])
    shift = math.hypot(moved[0] - reference[names[2]][MOVED][0], moved[1] - reference[names[2]][MOVED][1])
    print("moved point: saved (%.2f, %.2f), dropped at (%.2f, %.2f): %.2f px off, %.2f px from the detector's; "
          "other points: worst %.4f px from mien detect" % (moved[0], moved[1], expected[0], expected[1], off, shift,
                                                            worst_other))
    if worst_other > 1e-3:
        fail("points other than the moved one differ from mien detect's by up to %.4f px" % worst_other)
    if off > 1.5 / scale:  # a drag lands on whole screen pixels
        fail("the moved point was saved %.2f px from where it was dropped" % off)
    if shift < 5:
        fail("the moved point was not saved moved (%.2f px from the detector's)" % shift)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: queue_folder")


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool", "import"))
