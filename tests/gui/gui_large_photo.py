#!/usr/bin/python3
"""GUI test: opening an 8000x8000 photo keeps the window drawing (issue 13, item 2).

Makes an 8000x8000 JPEG from a London photo. The app starts on a small London photo
(so the window draws a photo, as it will during the load) with --frame-log; after 150
frames of that (the baseline before) it opens the big one by File > Open's command,
and after the load draws 150 more (the baseline after). While it loads:
  - a 1000x1000 preview (the JPEG decoded at 1/8) is open at once, in the photo's own
    8000x8000 pixels, and the view does not move when the photo replaces it;
  - a point clicked on the preview lands where it was clicked, in the photo's pixels;
  - the status bar shows the job's progress in MB read and a Cancel button, and the
    progress rises through the decode.
Frame intervals (the frame log): every frame drawn while the job ran, and the frames
as the photo lands, came less than 100 ms after the one before. That is judged when
the machine is quiet enough to tell (both baselines under 50 ms); on a loaded, shared
machine a window with nothing to do misses 100 ms by itself, so the test then reports
the figures and skips that judgement. What is judged whatever the load: the CPU time
each frame cost the window (the frame log's cpu_ms: the process less the loader's
thread) stays under 100 ms, so no frame did a long piece of work itself (a decode,
a whole-texture upload). Harness: guilib.py.
"""
import os
import shutil

import guilib
from guilib import fail, skip

SIDE = 8000
LIMIT_MS = 100.0
QUIET_MS = 50.0


def stats(rows, column=1):
    values = sorted(r[column] for r in rows)
    if not values:
        return "none"
    return "%d frames, mean %.1f, p95 %.1f, max %.1f ms" % (
        len(values), sum(values) / len(values), values[int(0.95 * (len(values) - 1))], values[-1])


def inner(mien, assets):
    work = guilib.work_dir("large")
    photo = os.path.join(work, "big.jpg")
    # -sample (no filtering) makes the 64-megapixel file in a second or two.
    guilib.run("convert", os.path.join(guilib.ROOT, "data", "london", "images", "001_neutral.jpg"),
               "-sample", "%dx%d!" % (SIDE, SIDE), "-quality", "85", photo, timeout=120)
    small = guilib.london_face(work, "002", "neutral", annotate=False)
    frames = os.path.join(work, "frames.txt")
    args = [small, "--view", "annotate", "--frame-log", frames,
            "--exec", "wait 150; file.open %s; wait-job; wait 150" % photo]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the preview", lambda l: l["texts"].get("face.loading") == "1", timeout=120)
        # No screenshot while it loads: grabbing the X screen stalls Xvfb, and with it
        # the app's buffer swap, which is not what this measures.
        if layout["texts"].get("face.size") != "%dx%d" % (SIDE, SIDE):
            fail("the preview is open as %s, expected the photo's %dx%d" % (layout["texts"].get("face.size"), SIDE, SIDE))
        if layout["texts"].get("face.display") != "1000x1000":
            fail("the preview is %s, expected 1000x1000 (1/8)" % layout["texts"].get("face.display"))
        preview_view = layout["views"]["annotate"]
        if preview_view["image_size"] != [SIDE, SIDE]:
            fail("the view lays out %s, expected the photo's size" % preview_view["image_size"])
        # A click on the preview places point 0 at the photo's pixel under the cursor.
        target = (3100.0, 2900.0)
        clicked = guilib.place_points(app, "annotate", [target])[0]
        layout = app.wait("progress in MB", lambda l: "job.progress" in l["items"] and "job.cancel" in l["items"] and
                          " MB" in l["texts"].get("job.message", ""), timeout=120)
        print("while loading: " + layout["texts"]["job.message"])
        layout = app.wait("the photo to arrive", lambda l: "face.loading" not in l["texts"] and "job" not in l["texts"],
                          timeout=240)
        if layout["views"]["annotate"]["image_origin"] != preview_view["image_origin"] or \
                layout["views"]["annotate"]["scale"] != preview_view["scale"]:
            fail("the view moved when the photo arrived: %s, on the preview %s" % (layout["views"]["annotate"], preview_view))
        if layout["texts"].get("face.display") != "2000x2000":
            fail("the photo is drawn from %s, expected its 2000x2000 copy" % layout["texts"].get("face.display"))
        if int(layout["values"]["placed"]) != 1:
            fail("%s points after the photo arrived, expected the 1 placed on the preview" % layout["values"]["placed"])
        # The baseline after: the script's last 150 frames (the log is written twice a second).
        guilib.wait_for_file("150 frames after the load", frames, timeout=90,
                             predicate=lambda p: frames_after_job(p) >= 150)
        app.key("ctrl+s")
        annotation = guilib.wait_for_file("the annotation", os.path.join(work, "big.fcp.json"))
        app.screenshot(os.path.join(work, "open.png"), settle=0.3)
        app.quit()
    point = guilib.read_json(annotation)["points"][0]
    # The click lands on a whole screen pixel; one screen pixel is 1/scale photo pixels.
    tolerance = 1.0 / preview_view["scale"]
    if abs(point[0] - clicked[0]) > 0.01 or abs(point[1] - clicked[1]) > 0.01 or \
            abs(point[0] - target[0]) > tolerance or abs(point[1] - target[1]) > tolerance:
        fail("point 0 was saved at %s; clicked at %s on the preview (aimed at %s, one screen pixel = %.1f photo pixels)"
             % (point, clicked, target, tolerance))

    rows = [line.split() for line in open(frames) if not line.startswith("#")]
    rows = [(int(r[0]), float(r[1]), int(r[2]), float(r[3]), float(r[4]), int(r[5])) for r in rows]
    job = [i for i, r in enumerate(rows) if r[2] == 1]
    first, last = job[0], job[-1]
    before = rows[first - 140:first]
    during = rows[first:last + 1]
    landing = rows[last + 1:last + 11]  # the display copy goes up in steps (live_warp.cpp)
    after = rows[last + 11:last + 151]
    preview = [r for r in during if r[5] == 1]
    fractions = sorted(set(r[3] for r in during if r[3] >= 0))
    print("baseline before (a 675x675 photo, no job): interval %s; window CPU %s" % (stats(before), stats(before, 4)))
    print("while loading: interval %s; window CPU %s" % (stats(during), stats(during, 4)))
    print("as the photo lands: interval %s; window CPU %s" % (stats(landing), stats(landing, 4)))
    print("baseline after (the 2000x2000 copy, no job): interval %s; window CPU %s" % (stats(after), stats(after, 4)))
    print("frames on the preview: %d; progress values reported: %d (max %.2f)" %
          (len(preview), len(fractions), max(fractions) if fractions else -1))
    if len(during) < 10:
        fail("only %d frames were drawn while the photo loaded" % len(during))
    if len(preview) < 5:
        fail("only %d frames showed the preview" % len(preview))
    if len(fractions) < 5 or max(fractions) < 0.85:
        fail("the progress did not rise through the load: %s" % fractions)
    judged = during + landing
    costly = [r for r in judged if r[4] > LIMIT_MS]
    if costly:
        fail("%d frame(s) cost the window more than %.0f ms of CPU while the photo loaded or landed (worst %.1f ms)"
             % (len(costly), LIMIT_MS, max(r[4] for r in costly)))
    over = [r for r in judged if r[1] > LIMIT_MS]
    quiet = max(r[1] for r in before) < QUIET_MS and max(r[1] for r in after) < QUIET_MS
    if over and not quiet:
        # Frames of 50+ ms with nothing to do: the machine is shared and loaded, and a
        # 100 ms stall cannot be told from its own. The CPU check above still holds.
        skip("this machine is too loaded to judge the intervals (baselines up to %.1f / %.1f ms with no job); "
             "%d of %d frames over %.0f ms while loading; each frame's CPU under %.0f ms"
             % (max(r[1] for r in before), max(r[1] for r in after), len(over), len(judged), LIMIT_MS, LIMIT_MS))
    if over:
        fail("%d frame(s) came more than %.0f ms apart while the photo loaded (worst %.1f ms)"
             % (len(over), LIMIT_MS, max(r[1] for r in over)))
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: large_photo")


def frames_after_job(path):
    seen_job, after = False, 0
    for line in open(path):
        if line.startswith("#"):
            continue
        job = line.split()[2] == "1"
        seen_job = seen_job or job
        after = 0 if job else (after + 1 if seen_job else 0)
    return after


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool", "import", "convert"))
