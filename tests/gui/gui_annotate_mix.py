#!/usr/bin/python3
"""GUI test, driven as a user would drive the app.

Under Xvfb: start `mien` on a copy of the bundled photo WITHOUT its annotation, place
all 30 FCPs by synthetic mouse clicks (xdotool), open Mix, drag the "happy" slider,
undo and redo that drag (one drag = one undo step), save with Ctrl+S, quit with Ctrl+Q.
Then check
  - the saved annotation: 30 points, each within half a screen pixel (in image pixels)
    of where it was clicked;
  - screenshots of the window before and after the drag: the synthesized face changed
    around the mouth and did not change in the image corners; the neutral face did not
    change at all.
The harness (Xvfb, xdotool, the layout report the clicks are aimed with) is guilib.py.
"""
import os
import shutil

import guilib
from guilib import fail


def inner(mien, assets):
    work = guilib.work_dir("annotate")
    photo = os.path.join(work, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)  # no annotation beside it
    reference = guilib.read_json(os.path.join(assets, "faces", "astronaut.fcp.json"))["points"]
    if len(reference) != 30:
        fail("bundled annotation has %d points" % len(reference))
    with guilib.GuiApp(mien, [photo, "--no-autosave-prompt", "--stats"], work, env=guilib.app_env(work, assets),
                       window_name="face.png") as app:
        layout = app.wait("the annotate view", lambda l: l["texts"]["view"] == "annotate" and "annotate" in l["views"])
        scale = layout["views"]["annotate"]["scale"]
        clicked = guilib.place_points(app, "annotate", reference)
        print("placed 30 points by clicking")

        app.click_item("tab.mix", layout)
        layout = app.wait("the mix view", lambda l: l["texts"]["view"] == "mix" and "synthesized" in l["views"]
                          and "mix.slider.happy" in l["items"])
        before = app.screenshot(os.path.join(work, "before.png"), settle=0.5)

        # Drag the happy slider from its left end to its right end.
        x, y, w, h = layout["items"]["mix.slider.happy"]
        app.drag(x + 3, y + h / 2, x + 3 + (w - 4), y + h / 2, steps=40)
        layout = app.wait("happy = 1", lambda l: l["values"]["mix.happy"] > 0.99)
        app.mouse_away()
        after = app.screenshot(os.path.join(work, "after.png"))

        # One drag = one undo step: Ctrl+Z back to 0, Ctrl+Shift+Z to 1 again; the
        # points placed before stay.
        app.key("ctrl+z")
        app.wait("undo of the drag", lambda l: l["values"]["mix.happy"] == 0 and l["values"]["placed"] == 30)
        app.key("ctrl+shift+z")
        app.wait("redo of the drag", lambda l: l["values"]["mix.happy"] > 0.99)

        saved = os.path.join(work, "face.fcp.json")
        if os.path.exists(saved):
            fail("annotation saved before Ctrl+S")
        if "*" not in layout["texts"]["title"]:
            fail("title shows no unsaved marker: " + layout["texts"]["title"])
        app.key("ctrl+s")
        app.wait("the save", lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved))
        app.quit("ctrl+q")
        for line in app.log_text().splitlines():
            if line.startswith("stats:"):
                print("  " + line.strip())

    # The saved annotation.
    points = guilib.read_json(saved)["points"]
    if len(points) != 30:
        fail("saved %d points, expected 30" % len(points))
    # A click lands on a whole screen pixel; the app maps that pixel's position back
    # to the image. Tolerance: float rounding only (the expected value is computed the
    # same way from the same layout).
    worst = max(abs(p[0] - c[0]) + abs(p[1] - c[1]) for p, c in zip(points, clicked))
    if worst > 1e-3:
        fail("saved points differ from the clicked positions by up to %.4f px" % worst)
    far = max(abs(p[0] - r[0]) + abs(p[1] - r[1]) for p, r in zip(points, reference))
    if far > 1.0 / scale + 1e-6:
        fail("saved points are %.3f px from the aimed ones (more than one screen pixel)" % far)
    print("saved annotation: 30 points, max %.4f px from the clicks" % worst)

    # The screenshots: synthesized image changed at the mouth, not in its corners.
    synth = layout["views"]["synthesized"]
    neutral = layout["views"]["neutral"]
    mouth = [reference[i] for i in range(18, 30)]
    mx0 = min(p[0] for p in mouth) - 10
    mx1 = max(p[0] for p in mouth) + 10
    my0 = min(p[1] for p in mouth) - 10
    my1 = max(p[1] for p in mouth) + 10
    iw, ih = synth["image_size"]
    corner = 48  # image pixels: far outside the face ring, where the warp is the identity
    rect = guilib.view_rect
    checks = {
        "mouth (synthesized)": (rect(synth, mx0, my0, mx1, my1), "changed"),
        "top-left corner": (rect(synth, 0, 0, corner, corner), "same"),
        "top-right corner": (rect(synth, iw - corner, 0, iw, corner), "same"),
        "bottom-left corner": (rect(synth, 0, ih - corner, corner, ih), "same"),
        "bottom-right corner": (rect(synth, iw - corner, ih - corner, iw, ih), "same"),
        "mouth (neutral)": (rect(neutral, mx0, my0, mx1, my1), "same"),
    }
    for name, (r, expect) in checks.items():
        d = guilib.mean_abs_diff(guilib.crop_rgb(before, *r), guilib.crop_rgb(after, *r))
        print("  %-22s mean |after - before| = %.3f (expected %s)" % (name, d, expect))
        # Changed: a happy mouth moves its corners several pixels, so a clear mean
        # change; same: the identity part of the warp copies the image exactly (GL
        # samples texel centres), 0.5 allows for nothing but display rounding.
        if expect == "changed" and d < 4.0:
            fail(name + " did not change enough (%.3f)" % d)
        if expect == "same" and d > 0.5:
            fail(name + " changed (%.3f)" % d)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
