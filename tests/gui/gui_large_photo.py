#!/usr/bin/python3
"""GUI test: opening an 8000x8000 photo keeps the window drawing (issue 13, item 2).

Makes an 8000x8000 JPEG from a London photo. The app starts on a small London photo
(so the window draws a photo, as it will during the load) with --frame-log; after 150
frames of that (the baseline before) it opens the big one by File > Open's command,
and after the load draws 200 more (the landing and the baseline after). While it loads:
  - a 1000x1000 preview (the JPEG decoded at 1/8) is open at once, in the photo's own
    8000x8000 pixels, and the view does not move when the photo replaces it;
  - a point clicked on the preview lands where it was clicked, in the photo's pixels
    (the test says when the load was so quick that the click came after it);
  - the status bar shows the job's progress bar and a Cancel button with the preview,
    the decode's progress in MB (seen in the layout, or, as the decode can now take
    0.2 s, known from the frame log's fractions between RESERVE_SHARE and 0.9, which
    only that progress reports), and the progress rises through the load: first while
    the photo's 192 MB of memory is faulted in ("reserving memory ...", up to
    RESERVE_SHARE: app_jobs.cpp, mien/pixel_memory.h), then through the decode (the
    times to the preview, to the first value above 0 and to 0.9 are printed).
Frame intervals (the frame log, frame_log.h), over every frame drawn while the job ran
and the 30 as the photo lands (its display copy's textures go up in steps: live_warp.cpp):
  - always: no frame cost the window 100 ms of CPU (cpu_ms: the process less the
    loader's thread), and none kept the UI thread itself busy for 40 ms of CPU (ui_cpu),
    so no frame did a long piece of work (a decode, a copy or conversion of the photo, a
    whole texture allocation or upload). CPU time is what the machine's load inflates
    least; at load 11 the worst frames cost 40 and 16 ms (Annotate), 49 and 36 (Teach,
    whose first frame with the photo also builds its page: 50 ms for the UI thread there).
    The interval less the time the UI and GL threads waited for a core (the kernel's
    run delay) is printed, not judged: it shows the app's own waits (117 ms of a 153 ms
    frame at load 2.5, when the edit journal still flushed on the UI thread), but on a
    busy machine also waits that are not the app's. Should a baseline frame, with no
    job, cost more than a limit (a 130 ms one was seen at load 11), that frame's cost
    is the limit: the machine's own is not judged;
  - the issue's own criterion, none over 100 ms wall clock, judged when the machine is
    quiet enough to tell: both baselines (150 frames before the load on a small photo
    and after it on the display copy, no job) under 50 ms. On a loaded, shared machine a
    window with nothing to do misses 100 ms by itself; the test then says it did not
    judge that and why, and passes or fails on the checks above. With
    MIEN_LARGE_PHOTO_ATTEMPTS=N an unjudged run is tried again, up to N runs; the first
    judged one gives the verdict (a judged run is never retried). The line before PASS
    says "VERDICT ...: met" only when the rule was judged.
The figures (mean, p95, max of the intervals; of the intervals less the time the UI
thread and the GL threads waited for a core, the kernel's run delay; the window's CPU;
the load average; the five longest frames and where their time went) are printed for
every run. Then the app is started again on the same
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
# The share of the open's progress bar given to faulting the photo's memory in before
# the decode (kReserveShare, app/gui/app_jobs.cpp).
RESERVE_SHARE = 0.15

# Frame log columns (frame_log.h).
INTERVAL, JOB, FRACTION, CPU, PHOTO, EVENTS, UPLOAD, UI_CPU, UI_QUEUED, GL_QUEUED, TIME_S, JOURNAL_MS = \
    1, 2, 3, 4, 5, 6, 8, 12, 13, 14, 15, 16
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
    attempts = max(1, int(os.environ.get("MIEN_LARGE_PHOTO_ATTEMPTS", "1")))
    verdicts = []
    for attempt in range(1, attempts + 1):
        if attempts > 1:
            print("attempt %d of %d (load average %s)" % (attempt, attempts, loadavg()))
        before, during, landing, after = open_large(mien, assets, work, photo, small, attempt)
        verdict = judge("while the photo loaded or landed", during + landing, (before, after))
        verdicts.append(verdict)
        if verdict == "judged":
            break  # a quiet run's verdict is the verdict; only an unjudged run is tried again
    teach_verdict = teach(mien, assets, work, photo, (before, after))
    shutil.rmtree(work, ignore_errors=True)
    print("VERDICT (the issue's criterion, no interval over %.0f ms wall clock while an 8000x8000 photo opens): %s; "
          "in Teach: %s" % (LIMIT_MS, "met, judged on a quiet attempt" if "judged" in verdicts else
                            "not judged in %d attempt(s): the machine was too busy (baselines over %.0f ms); the "
                            "CPU checks passed" % (len(verdicts), QUIET_MS), teach_verdict))
    print("PASS: large_photo")


def open_large(mien, assets, work, photo, small, attempt):
    """One run of the app: the small photo, then the large one opened by command. Checks
    the preview, the click on it, the progress and the landing; returns the frame log's
    (baseline before, while loading, as the photo lands, baseline after)."""
    frames = os.path.join(work, "frames-%d.txt" % attempt)
    annotation = os.path.join(work, "big.fcp.json")
    for stale in (annotation, os.path.join(work, "big.fcp.journal")):
        if os.path.exists(stale):
            os.remove(stale)
    args = [small, "--view", "annotate", "--frame-log", frames,
            "--exec", "wait 150; file.open %s; wait-job; wait 200" % photo]
    with guilib.GuiApp(mien, args, work, tag="open-%d" % attempt, env=guilib.app_env(work, assets)) as app:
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
        if "job.progress" not in layout["items"] or "job.cancel" not in layout["items"]:
            fail("the preview is shown without the job's progress bar and Cancel: %s" % sorted(layout["items"]))
        # A click on the preview places point 0 at the photo's pixel under the cursor.
        target = (3100.0, 2900.0)
        clicked = guilib.place_points(app, "annotate", [target])[0]
        on_preview = app.layout()["texts"].get("face.loading") == "1"
        # The decode's progress text ("decoding big.jpg: 0.5 of 2.6 MB") lasts as long as
        # the decode: 0.2-1 s, which a look at the layout now and then can miss. The
        # frame log's fraction then says the same (checked below): values between
        # RESERVE_SHARE and 0.9 come only from the decode's progress, which sets that
        # text with them.
        seen = []

        def arrived(l):
            message = l["texts"].get("job.message", "")
            if message.startswith("decoding") and " MB" in message and not seen:
                seen.append(l["texts"]["job.message"])
            return "face.loading" not in l["texts"] and "job" not in l["texts"]
        layout = app.wait("the photo to arrive", arrived, timeout=240)
        print("while loading: %s; the point was placed %s" % (
            seen[0] if seen else "(the decode's text in MB came and went between two looks at the layout)",
            "on the preview" if on_preview else "after the photo had arrived (the load was that quick)"))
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
        guilib.wait_for_file("the annotation", annotation)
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
        shutil.copy(frames, os.environ["MIEN_FRAME_LOG_COPY"] + ("" if attempt == 1 else ".%d" % attempt))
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
    worst(during + landing)
    print("progress: %s" % progress_figures(during))
    print("frames on the preview: %d; progress values reported: %d (max %.2f)" %
          (len(preview), len(fractions), max(fractions) if fractions else -1))
    if len(during) < 10:
        fail("only %d frames were drawn while the photo loaded" % len(during))
    if len(preview) < 5:
        fail("only %d frames showed the preview" % len(preview))
    # Rising through the load: from 0 to 0.85 or more with values between (how many
    # depends on how many frames the decode spans: 3 to 15 here, at 0.2-4 s).
    if not fractions or max(fractions) < 0.85 or not any(0 < f < 0.85 for f in fractions):
        fail("the progress did not rise through the load: %s" % fractions)
    if not seen and not any(RESERVE_SHARE < f < 0.9 for f in fractions):
        fail("no progress in MB was shown: neither seen in the layout nor in the frame log (%s)" % fractions)
    if len(before) < 100 or len(after) < 100:
        fail("baselines of %d and %d frames, expected 140 each" % (len(before), len(after)))
    return before, during, landing, after


def worst(rows, count=5):
    """Prints the frames with the longest intervals and where their time went."""
    names = ("interval", "cpu", "events", "jobs", "upload", "ui", "render", "swap", "ui_cpu", "ui_queued", "gl_queued")
    columns = (INTERVAL, CPU, EVENTS, 7, UPLOAD, 9, 10, 11, UI_CPU, UI_QUEUED, GL_QUEUED)
    for r in sorted(rows, key=lambda r: -r[INTERVAL])[:count]:
        extra = ", journal %.1f" % r[JOURNAL_MS] if len(r) > JOURNAL_MS else ""
        print("  frame %d: " % r[0] + ", ".join("%s %.1f" % (n, r[c]) for n, c in zip(names, columns)) + extra + " ms")


def progress_figures(during):
    """From the job's start: the preview, the first progress above 0 (the photo's memory
    being faulted in), the first above RESERVE_SHARE (the decode), 0.9, and the end."""
    t0 = during[0][TIME_S]
    rising = [r for r in during if r[FRACTION] > 0]
    if not rising:
        return "never above 0"
    preview = next((r[TIME_S] - t0 for r in during if r[PHOTO] == 1), float("nan"))
    decoding = next((r[TIME_S] - t0 for r in during if r[FRACTION] > RESERVE_SHARE), float("nan"))
    return ("the preview after %.2f s, the first value above 0 after %.2f s (%.3f), the decode's after %.2f s, "
            "0.9 after %.2f s, the job took %.2f s" % (
                preview, rising[0][TIME_S] - t0, rising[0][FRACTION], decoding,
                next((r[TIME_S] - t0 for r in during if r[FRACTION] >= 0.9), float("nan")), during[-1][TIME_S] - t0))


def judge(what, judged, baselines, ui_cpu_limit=None):
    """The checks of the docstring over the frames `judged`; `baselines`: the frames
    drawn with no job before and after the load. Returns "judged" when the wall-clock
    rule was judged (and held: it fails otherwise), else "not judged"."""
    ui_cpu_limit = ui_cpu_limit or UI_CPU_LIMIT_MS
    quiet = tuple(max(r[INTERVAL] for r in b) for b in baselines)
    # CPU time is what load inflates least, but not nothing: on this VM a frame with no
    # job at all has cost the window 130 ms at load 11 (llvmpipe's threads). A limit the
    # machine breaks by itself would judge the machine, so it is raised to the worst
    # baseline frame when that is higher, and the test says so. The same for the
    # interval less the time the UI and GL threads waited for a core (own_ms): what is
    # left is the app's own doing, its work and its waits (a disk flush, the X server).
    # The frames' own time (the interval less the UI and GL threads' run delay) is
    # printed, not judged: on a busy machine it still holds waits that are not the
    # app's (the X server's, a second GL thread's): 105 ms in a landing frame at load 12,
    # 111 ms in Teach's first frames at load 7.5, with the baselines' own under 50 ms.
    print("own time (interval less the run delay) %s: max %.1f ms; the baselines' %.1f / %.1f ms" % (
        what, max(own_ms(r) for r in judged), *(max(own_ms(r) for r in b) for b in baselines)))
    checks = [(CPU, LIMIT_MS, "cost the window"), (UI_CPU, ui_cpu_limit, "kept the UI thread busy for")]
    for column, limit, name in checks:
        value = column if callable(column) else (lambda r, c=column: r[c])
        idle = max(value(r) for b in baselines for r in b)
        if idle > limit:
            print("note: a frame with no job %s %.1f ms: that is the limit %s instead of %.0f ms"
                  % (name, idle, what, limit))
            limit = idle
        costly = [r for r in judged if value(r) > limit]
        if costly:
            worst_row = max(costly, key=value)
            fail("%d frame(s) %s more than %.0f ms %s (worst %.1f ms: frame %d)"
                 % (len(costly), name, limit, what, value(worst_row), worst_row[0]))
    over = [r for r in judged if r[INTERVAL] > LIMIT_MS]
    figures = "%d frames, max %.1f ms, %d over %.0f; baselines up to %.1f / %.1f ms; load average %s" % (
        len(judged), max(r[INTERVAL] for r in judged), len(over), LIMIT_MS, quiet[0], quiet[1], loadavg())
    if quiet[0] < QUIET_MS and quiet[1] < QUIET_MS:
        if over:
            fail("%d frame(s) came more than %.0f ms apart %s (worst %.1f ms), on a machine quiet enough to tell "
                 "(%s)" % (len(over), LIMIT_MS, what, max(r[INTERVAL] for r in over), figures))
        print("judged: no interval over %.0f ms wall clock %s (%s)" % (LIMIT_MS, what, figures))
        return "judged"
    # Frames of 50+ ms with nothing to do: the machine is shared and loaded, and a
    # 100 ms wall-clock interval cannot be told from its own. The checks above hold.
    print("not judged: the %.0f ms wall-clock limit %s, the baselines went over %.0f ms with no job (%s)"
          % (LIMIT_MS, what, QUIET_MS, figures))
    return "not judged"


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
    return judge("in Teach as the photo landed", landing, baselines, ui_cpu_limit=TEACH_UI_CPU_LIMIT_MS)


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
