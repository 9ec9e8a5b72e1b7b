#!/usr/bin/python3
"""GUI test: opening an 8000x8000 photo keeps the window drawing (issue 13, item 2).

Makes an 8000x8000 JPEG from a London photo. The app starts on a small London photo
(so the window draws a photo, as it will during the load) with --frame-log; after 150
frames of that (the baseline before) it opens the big one by File > Open's command,
and after the load draws 200 more (the landing and the baseline after). While it loads:
  - a 1000x1000 preview (the JPEG decoded at 1/8) is open at once, in the photo's own
    8000x8000 pixels, and the view does not move when the photo replaces it;
  - a point clicked on the preview lands where it was clicked, in the photo's pixels;
  - the status bar shows the job's progress in MB read and a Cancel button, and the
    progress rises through the decode.
Frame intervals (the frame log, frame_log.h), over every frame drawn while the job ran
and the 30 as the photo lands (its display copy's textures go up in steps: live_warp.cpp):
  - always: no frame cost the window 100 ms of CPU (cpu_ms: the process less the
    loader's thread), and none kept the UI thread itself busy for 40 ms of CPU (ui_cpu),
    so no frame did a long piece of work (a decode, a copy or conversion of the photo, a
    whole texture allocation or upload). CPU time is what the machine's load inflates
    least; at load 11 the worst frames cost 40 and 16 ms (Annotate), 49 and 36 (Teach,
    whose first frame with the photo also builds its page: 50 ms for the UI thread there).
    Should a baseline frame, with no job, cost more than a limit (a 130 ms one was seen
    at load 11), that frame's cost is the limit: the machine's own is not judged;
  - the issue's own criterion, none over 100 ms wall clock, judged when the machine is
    quiet enough to tell: both baselines (150 frames before the load on a small photo
    and after it on the display copy, no job) under 50 ms. On a loaded, shared machine a
    window with nothing to do misses 100 ms by itself; the test then says it did not
    judge that and why, and passes or fails on the CPU checks above.
The figures (mean, p95, max of the intervals; of the intervals less the time the UI
thread and the GL threads waited for a core, the kernel's run delay; the window's CPU;
the load average) are printed for every run. Then the app is started again on the same
photo, annotated, in the Teach view at step 6: its panels draw the display copy (checked
in a screenshot), which goes up in steps, and the same checks hold for the 60 frames after
the photo lands. Harness: guilib.py.
"""
import json
import os
import shutil

import guilib
from guilib import fail

SIDE = 8000
LIMIT_MS = 100.0
QUIET_MS = 50.0
LANDING_FRAMES = 30

# Frame log columns (frame_log.h).
INTERVAL, JOB, FRACTION, CPU, PHOTO, EVENTS, UPLOAD, UI_CPU, UI_QUEUED, GL_QUEUED = 1, 2, 3, 4, 5, 6, 8, 12, 13, 14
# The UI thread's own CPU in one frame: the work it did itself. Idle frames cost it 1-3
# ms; the old landing cost it 47-56 ms in each of two frames (allocating two 16 MB
# textures from cold memory, at load 4), the new one under 10 ms.
UI_CPU_LIMIT_MS = 40.0
TEACH_UI_CPU_LIMIT_MS = 50.0


def stats(rows, column=1):
    values = sorted(column(r) if callable(column) else r[column] for r in rows)
    if not values:
        return "none"
    return "%d frames, mean %.1f, p95 %.1f, max %.1f ms" % (
        len(values), sum(values) / len(values), values[int(0.95 * (len(values) - 1))], values[-1])


def own_ms(r):
    """The interval less the time the UI thread and the GL threads waited for a core."""
    return max(0.0, r[INTERVAL] - r[UI_QUEUED] - r[GL_QUEUED])


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def inner(mien, assets):
    print("load average at the start: " + loadavg())
    work = guilib.work_dir("large")
    photo = os.path.join(work, "big.jpg")
    # -sample (no filtering) makes the 64-megapixel file in a second or two.
    guilib.run("convert", os.path.join(guilib.ROOT, "data", "london", "images", "001_neutral.jpg"),
               "-sample", "%dx%d!" % (SIDE, SIDE), "-quality", "85", photo, timeout=120)
    small = guilib.london_face(work, "002", "neutral", annotate=False)
    frames = os.path.join(work, "frames.txt")
    args = [small, "--view", "annotate", "--frame-log", frames,
            "--exec", "wait 150; file.open %s; wait-job; wait 200" % photo]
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
        # The landing and the baseline after: the script's last 200 frames (the log is
        # written twice a second).
        guilib.wait_for_file("200 frames after the load", frames, timeout=90,
                             predicate=lambda p: frames_after_job(p) >= 200)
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

    if os.environ.get("MIEN_FRAME_LOG_COPY"):  # for a look at the phases afterwards
        shutil.copy(frames, os.environ["MIEN_FRAME_LOG_COPY"])
    rows = [[float(x) for x in line.split()] for line in open(frames) if not line.startswith("#")]
    job = [i for i, r in enumerate(rows) if r[JOB] == 1]
    first, last = job[0], job[-1]
    before = rows[first - 140:first]
    during = rows[first:last + 1]
    landing = rows[last + 1:last + 1 + LANDING_FRAMES]
    # The baseline after: the script's frames after the landing, up to the first that
    # waited for events (the script has ended and the window idles).
    after = []
    for r in rows[last + 1 + LANDING_FRAMES:last + 1 + LANDING_FRAMES + 140]:
        if r[EVENTS] >= 100:
            break
        after.append(r)
    preview = [r for r in during if r[PHOTO] == 1]
    fractions = sorted(set(r[FRACTION] for r in during if r[FRACTION] >= 0))
    print("load average at the end: " + loadavg())
    for name, part in (("baseline before (a 675x675 photo, no job)", before), ("while loading", during),
                       ("as the photo lands", landing), ("baseline after (the 2000x2000 copy, no job)", after)):
        print("%s: interval %s; less the run delay %s; window CPU %s; UI thread CPU %s; UI thread's run delay %s"
              % (name, stats(part), stats(part, own_ms), stats(part, CPU), stats(part, UI_CPU), stats(part, UI_QUEUED)))
    print("frames on the preview: %d; progress values reported: %d (max %.2f)" %
          (len(preview), len(fractions), max(fractions) if fractions else -1))
    if len(during) < 10:
        fail("only %d frames were drawn while the photo loaded" % len(during))
    if len(preview) < 5:
        fail("only %d frames showed the preview" % len(preview))
    # Rising through the load: from 0 to 0.85 or more with values between (how many
    # depends on how many frames the decode spans: 3 to 15 here, at 1-4 s).
    if not fractions or max(fractions) < 0.85 or not any(0 < f < 0.85 for f in fractions):
        fail("the progress did not rise through the load: %s" % fractions)
    if len(before) < 100 or len(after) < 100:
        fail("baselines of %d and %d frames, expected 140 each" % (len(before), len(after)))
    judge("while the photo loaded or landed", during + landing, (before, after))
    teach(mien, assets, work, photo, (before, after))
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: large_photo")


def judge(what, judged, baselines, ui_cpu_limit=None):
    """The checks of the docstring over the frames `judged`; `baselines`: the frames
    drawn with no job before and after the load."""
    ui_cpu_limit = ui_cpu_limit or UI_CPU_LIMIT_MS
    quiet = tuple(max(r[INTERVAL] for r in b) for b in baselines)
    # CPU time is what load inflates least, but not nothing: on this VM a frame with no
    # job at all has cost the window 130 ms at load 11 (llvmpipe's threads). A limit the
    # machine breaks by itself would judge the machine, so it is raised to the worst
    # baseline frame when that is higher, and the test says so.
    for column, limit, name in ((CPU, LIMIT_MS, "cost the window"), (UI_CPU, ui_cpu_limit, "kept the UI thread busy for")):
        idle = max(r[column] for b in baselines for r in b)
        if idle > limit:
            print("note: a frame with no job %s %.1f ms of CPU: that is the limit %s instead of %.0f ms"
                  % (name, idle, what, limit))
            limit = idle
        costly = [r for r in judged if r[column] > limit]
        if costly:
            worst = max(costly, key=lambda r: r[column])
            fail("%d frame(s) %s more than %.0f ms of CPU %s (worst %.1f ms: frame %d)"
                 % (len(costly), name, limit, what, worst[column], worst[0]))
    over = [r for r in judged if r[INTERVAL] > LIMIT_MS]
    if quiet[0] < QUIET_MS and quiet[1] < QUIET_MS:
        if over:
            fail("%d frame(s) came more than %.0f ms apart %s (worst %.1f ms), on a machine quiet enough to tell "
                 "(baselines up to %.1f / %.1f ms)" % (len(over), LIMIT_MS, what, max(r[INTERVAL] for r in over), *quiet))
        print("judged: no interval over %.0f ms wall clock %s (%d frames, max %.1f ms; baselines up to %.1f / %.1f ms)"
              % (LIMIT_MS, what, len(judged), max(r[INTERVAL] for r in judged), *quiet))
    else:
        # Frames of 50+ ms with nothing to do: the machine is shared and loaded, and a
        # 100 ms wall-clock interval cannot be told from its own. The checks above hold.
        print("not judged: the %.0f ms wall-clock limit %s (baselines up to %.1f / %.1f ms with no job, over %.0f); "
              "%d of %d frames over it" % (LIMIT_MS, what, quiet[0], quiet[1], QUIET_MS, len(over), len(judged)))


def teach(mien, assets, work, photo, baselines):
    """The Teach view on the same photo, annotated: its panels draw the 2000x2000 display
    copy, uploaded in steps like Annotate's (an 8000x8000 texture would be 256 MB), with
    the same frame checks from the moment the photo lands."""
    scale = SIDE / 675.0  # -sample scaled the 675x675 London photo to SIDE x SIDE
    points = [[x * scale, y * scale] for x, y in guilib.london_points("001", "neutral")]
    with open(os.path.join(work, "big.fcp.json"), "w") as f:
        json.dump({"format": "mien-annotation", "version": 1, "schema": "fcp30", "image": "big.jpg", "placed": 30,
                   "points": points}, f)
    frames = os.path.join(work, "frames-teach.txt")
    args = [photo, "--view", "teach", "--no-autosave-prompt", "--frame-log", frames, "--exec",
            "wait-job; teach.step 6; wait 120"]  # step 6 (Warp) draws the photo twice, warped by the model
    with guilib.GuiApp(mien, args, work, tag="teach", env=guilib.app_env(work, assets)) as app:
        layout = app.wait("Teach drawing the display copy", lambda l: l["texts"].get("view") == "teach"
                          and l["texts"].get("teach.texture") == "2000x2000" and l["values"].get("teach.uploading") == 0
                          and l["values"].get("teach.step") == 6,
                          timeout=240)
        guilib.wait_for_file("120 frames after the load", frames, timeout=90,
                             predicate=lambda p: frames_after_job(p) >= 120)
        app.mouse_away()
        shot = app.screenshot(os.path.join(work, "teach.png"), settle=0.3)
        app.quit()
    # The page's figure shows the photo: a bright face, not the dark empty panels with
    # the mesh drawn over them (as while the texture goes up).
    x, y, w, h = (int(v) for v in layout["items"]["teach.figure"])
    rgb = guilib.crop_rgb(shot, x, y, w, h)
    grey = [sum(rgb[i:i + 3]) / 3.0 for i in range(0, len(rgb), 3)]
    mean = sum(grey) / len(grey)
    spread = (sum((g - mean) ** 2 for g in grey) / len(grey)) ** 0.5
    print("Teach on the photo: figure %dx%d, grey mean %.1f, standard deviation %.1f" % (w, h, mean, spread))
    if mean < 80 or spread < 20:
        fail("Teach's figure is dark or flat (grey mean %.1f, standard deviation %.1f): the photo is not drawn"
             % (mean, spread))
    if os.environ.get("MIEN_FRAME_LOG_COPY"):
        shutil.copy(frames, os.environ["MIEN_FRAME_LOG_COPY"] + ".teach")
    rows = [[float(x) for x in line.split()] for line in open(frames) if not line.startswith("#")]
    job = [i for i, r in enumerate(rows) if r[JOB] == 1]
    if not job:
        fail("no frame was drawn while the photo loaded in Teach")
    landing = rows[job[-1] + 1:job[-1] + 1 + 60]
    print("Teach, as the photo lands: interval %s; less the run delay %s; window CPU %s; UI thread CPU %s"
          % (stats(landing), stats(landing, own_ms), stats(landing, CPU), stats(landing, UI_CPU)))
    # Teach's first frame with the photo builds its page (the rigs, the overlay layers,
    # step 6's triangle figures in the photo's pixels): 34-36 ms of the UI thread at load
    # 10-11, and 10-16 ms a frame after. The upload this checks would be far more (a
    # 2000x2000 texture in one call: 100-240 ms; the 8000x8000 photo's 256 MB, more).
    judge("in Teach as the photo landed", landing, baselines, ui_cpu_limit=TEACH_UI_CPU_LIMIT_MS)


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
