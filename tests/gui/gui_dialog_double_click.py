#!/usr/bin/python3
"""GUI test (issue 13, the new-user walk-through): a double click in the file dialog
opens the file at the first try, also when frames are slow.

Under load a frame took 150-400 ms, and the Open dialog sometimes needed a second double
click: Dear ImGui 1.86 sees the mouse once a frame, so two clicks in one slow frame were
one click, and clicks two frames apart were over its 0.30 s. The app now tells double
clicks from the button events themselves (app/gui/click_counter.h). Under Xvfb the app
runs with MIEN_TEST_FRAME_DELAY_MS=250 (every frame 250 ms longer, as a loaded machine
makes them); File > Open's dialog is opened with Ctrl+O and an entry is double-clicked
by xdotool (two clicks 90 ms apart: both fall into one frame, or into two), five times,
alternating two photos: each must open the photo double-clicked, the dialog gone.
Harness: guilib.py.
"""
import os
import shutil
import time

import guilib
from guilib import fail

DELAY_MS = 250
ROUNDS = 5


def settled_rect(app, name):
    """The widget's rectangle once it has stayed put for three slow frames (the dialog
    is placed, then centred, over its first frames)."""
    last = None
    for _ in range(40):
        rect = app.wait("the widget " + name, lambda l: name in l["items"])["items"][name]
        if rect == last:
            return rect
        last = rect
        time.sleep(3 * DELAY_MS / 1000.0 + 0.1)
    fail("the widget %s kept moving" % name)


def inner(mien, assets):
    work = guilib.work_dir("dblclick")
    photos = [guilib.london_face(work, subject, "neutral") for subject in ("002", "004")]
    names = [os.path.basename(p) for p in photos]
    env = guilib.app_env(work, assets, MIEN_TEST_FRAME_DELAY_MS=str(DELAY_MS))
    with guilib.GuiApp(mien, [photos[0], "--view", "annotate"], work, env=env, window_name=names[0]) as app:
        app.wait("the first photo", lambda l: "annotate" in l["views"])
        for round_ in range(ROUNDS):
            name = names[(round_ + 1) % 2]
            app.key("ctrl+o")
            app.wait("the Open dialog listing " + name,
                     lambda l: l["texts"].get("dialog.title") == "Open" and "dialog.entry." + name in l["items"],
                     timeout=30)
            app.move(*guilib.centre(settled_rect(app, "dialog.entry." + name)))
            time.sleep(3 * DELAY_MS / 1000.0)  # the hover settles
            started = time.time()
            guilib.run("xdotool", "click", "--repeat", "2", "--delay", "90", "1")
            app.wait("round %d: one double click on %s in the Open dialog (frames %d ms slower) to open it"
                     % (round_ + 1, name, DELAY_MS),
                     lambda l: "dialog.title" not in l["texts"] and name in l["texts"].get("title", ""), timeout=10)
            print("round %d: %s opened %.1f s after the double click" % (round_ + 1, name, time.time() - started))
        app.quit("ctrl+q")
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: dialog_double_click (%d double clicks, each opened its photo, frames %d ms slower)" % (ROUNDS, DELAY_MS))


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool"))
