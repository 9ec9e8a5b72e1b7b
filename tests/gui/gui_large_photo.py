#!/usr/bin/python3
"""GUI test: opening an 8000x8000 photo keeps the window drawing (issue 13, item 2).

Makes an 8000x8000 JPEG from a London photo, starts the app empty with --frame-log,
opens the photo by File > Open's command (file.open PATH), and while it loads checks
that the status bar shows the job's progress and a Cancel button (the layout report). Then: every frame drawn while the job ran came less than 100 ms after the
one before (the frame log), the photo is open at its full size, and it is drawn from
its reduced copy. Harness: guilib.py.
"""
import os
import shutil

import guilib
from guilib import fail, skip

SIDE = 8000
LIMIT_MS = 100.0


def inner(mien, assets):
    work = guilib.work_dir("large")
    photo = os.path.join(work, "big.jpg")
    # -sample (no filtering) makes the 64-megapixel file in a second or two.
    guilib.run("convert", os.path.join(guilib.ROOT, "data", "london", "images", "001_neutral.jpg"),
               "-sample", "%dx%d!" % (SIDE, SIDE), "-quality", "85", photo, timeout=120)
    frames = os.path.join(work, "frames.txt")
    args = ["--empty", "--view", "annotate", "--frame-log", frames, "--exec", "wait 200; file.open " + photo]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the load to start", lambda l: l["texts"].get("job", "").startswith("Open big.jpg"), timeout=60)
        # No screenshot while it loads: grabbing the X screen stalls Xvfb, and with it
        # the app's buffer swap, which is not what this measures.
        layout = app.wait("progress in the status bar", lambda l: "job.progress" in l["items"] and "job.cancel" in l["items"])
        if "decoding big.jpg" not in layout["texts"].get("job.message", "decoding big.jpg"):
            fail("the progress says " + layout["texts"]["job.message"])
        layout = app.wait("the photo to open", lambda l: "big.jpg" in l["texts"]["title"] and "job" not in l["texts"],
                          timeout=180)
        app.screenshot(os.path.join(work, "open.png"), settle=0.5)
        app.quit()
    if layout["texts"].get("face.size") != "%dx%d" % (SIDE, SIDE):
        fail("the open photo is %s, expected %dx%d" % (layout["texts"].get("face.size"), SIDE, SIDE))
    if layout["texts"].get("face.display") != "2000x2000":
        fail("the photo is drawn from %s, expected its 2000x2000 copy" % layout["texts"].get("face.display"))
    rows = [line.split() for line in open(frames) if not line.startswith("#")]
    during = [float(r[1]) for r in rows if r[2] == "1"]
    # The same window drawing continuously with no job (the script's "wait 200" keeps it
    # busy) is the machine's own baseline.
    first_job = next(i for i, r in enumerate(rows) if r[2] == "1")
    baseline = [float(r[1]) for r in rows[10:first_job]]
    print("baseline (no job): %d frames, interval max %.1f ms, mean %.1f ms" %
          (len(baseline), max(baseline), sum(baseline) / len(baseline)))
    if len(during) < 10:
        fail("only %d frames were drawn while the photo loaded" % len(during))
    worst = max(during)
    over = [d for d in during if d > LIMIT_MS]
    print("frames while loading: %d, interval max %.1f ms, mean %.1f ms, over %.0f ms: %d" %
          (len(during), worst, sum(during) / len(during), LIMIT_MS, len(over)))
    if over and max(baseline) > LIMIT_MS / 2:
        # Frames of 50+ ms with nothing to do: the machine is shared and overloaded, and a
        # 100 ms stall cannot be told from its own. (A decode on the UI thread is one
        # multi-second frame: that fails wherever the baseline is quiet.)
        skip("this machine is too loaded to tell: frames up to %.1f ms with no job; %d of %d frames over %.0f ms "
             "while loading" % (max(baseline), len(over), len(during), LIMIT_MS))
    if over:
        fail("%d frame(s) came more than %.0f ms apart while the photo loaded (worst %.1f ms)" % (len(over), LIMIT_MS, worst))
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: large_photo")


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool", "import", "convert"))
