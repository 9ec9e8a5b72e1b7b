#!/usr/bin/python3
"""GUI test (issue 13 item 3): the quit question's "Save all" saves every unsaved
document, one file dialog after another, then quits.

Under Xvfb: London 001's neutral is open in Annotate with its annotation beside it; a
script makes a training set of subjects 002 and 004 (neutral + smile labelled happy=1)
and trains it (train.run), so three documents are unsaved: the annotation (after a
point is dragged), the training set (never saved: it needs a file) and the trained
model (likewise). Then, as a user:
  - Ctrl+Q asks, naming all three; "Save all" saves the annotation in place and opens
    "Save training set"; Cancel there stops the quit: the app keeps running, says the
    training set is not saved, and the annotation stays saved;
  - Ctrl+Q again, "Save all": "Save training set" (its suggested name, Save), then
    "Save model" (Save), and the app exits by itself with status 0.
Checked on disk: the annotation has the dragged point where it was dropped (within a
screen pixel) and the other 29 as they were; the training set names both subjects with
their labels, and `mien train` reads it; the saved model is the app's trained additive
model and `mien synth` warps with it. Harness: guilib.py.
"""
import math
import os
import shutil

import guilib
from guilib import fail

MOVED = 10    # a point away from the crowded mouth, dragged on face 001
DRAG = (12, 8)  # screen pixels


def save_in_dialog(app, title, last=False):
    """Waits for the file dialog `title` and presses its Save (the suggested name).
    After the `last` one the app quits: no later layout is written to wait for."""
    layout = settled_dialog(app, title)
    name = layout["texts"].get("dialog.name", "")
    folder = layout["texts"].get("dialog.dir", "")
    app.click_item("dialog.ok")
    if not last:
        app.wait("the '%s' dialog to close" % title, lambda l: l["texts"].get("dialog.title") != title)
    return os.path.join(folder, name)


def settled_dialog(app, title):
    """The layout of the file dialog `title` (its buttons are clicked once they have
    stopped moving: guilib's click_item)."""
    return app.wait("the '%s' dialog" % title, lambda l: l["texts"].get("dialog.title") == title and "dialog.ok" in l["items"])


def inner(mien, assets):
    work = guilib.work_dir("saveall")
    face = guilib.london_face(work, "001", "neutral")
    annotation = os.path.join(work, "001_neutral.fcp.json")
    original = guilib.read_json(annotation)["points"]
    script = ["train.new"]
    for i, s in enumerate(("002", "004")):
        script += ["train.add-subject " + guilib.london_face(work, s, "neutral"),
                   "train.add-expressive " + guilib.london_face(work, s, "smile"), "train.label %d 0 happy=1" % i]
    script += ["train.run"]
    args = [face, "--no-autosave-prompt", "--view", "annotate", "--exec", "; ".join(script)]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        app.wait("the trained model", lambda l: l["texts"]["model"].startswith("trained additive"), timeout=60)
        app.click_item("tab.annotate")
        layout = app.wait("the annotate view", lambda l: l["texts"]["view"] == "annotate" and "annotate" in l["views"]
                          and l["values"]["placed"] == 30)
        view = layout["views"]["annotate"]
        (ox, oy), scale = view["image_origin"], view["scale"]
        px, py = original[MOVED]
        sx, sy = round(ox + px * scale), round(oy + py * scale)
        app.drag(sx, sy, sx + DRAG[0], sy + DRAG[1])
        app.wait("the drag to be an edit", lambda l: "*" in l["texts"]["title"])
        dropped = ((sx + DRAG[0] - ox) / scale, (sy + DRAG[1] - oy) / scale)
        app.mouse_away()

        # First round: Cancel in the second dialog stops the quit.
        app.key("ctrl+q")
        layout = app.wait("the unsaved-changes question", lambda l: "modal.save-quit" in l["items"])
        unsaved = layout["texts"].get("unsaved", "").split()
        if unsaved != ["annotation", "training-set", "model"]:
            fail("the quit question lists %s, expected the annotation, the training set and the model" % unsaved)
        app.click_item("modal.save-quit")  # once it has stopped moving (guilib)
        layout = settled_dialog(app, "Save training set")
        if guilib.read_json(annotation)["points"] == original:
            fail("Save all opened the training set's dialog before saving the annotation")
        app.click_item("dialog.cancel")
        layout = app.wait("the quit to stop", lambda l: "dialog.title" not in l["texts"]
                          and "not quitting" in l["texts"].get("status", ""))
        if not app.running():
            fail("the app quit although the training set's dialog was cancelled")
        if "the training set is not saved" not in layout["texts"]["status"]:
            fail("after Cancel the status says %r" % layout["texts"]["status"])
        print("Cancel in 'Save training set': %s" % layout["texts"]["status"])

        # Second round: Save, Save, and the app exits on its own.
        app.key("ctrl+q")
        layout = app.wait("the question again", lambda l: "modal.save-quit" in l["items"])
        if layout["texts"].get("unsaved", "").split() != ["training-set", "model"]:
            fail("the second question lists %r, expected the training set and the model" % layout["texts"].get("unsaved"))
        app.click_item("modal.save-quit")  # once it has stopped moving (guilib)
        training = save_in_dialog(app, "Save training set")
        model = save_in_dialog(app, "Save model", last=True)
        app.quit(keys=None)
    print("saved: %s, %s, %s" % (annotation, training, model))

    points = guilib.read_json(annotation)["points"]
    off = math.hypot(points[MOVED][0] - dropped[0], points[MOVED][1] - dropped[1])
    others = max(abs(a[0] - b[0]) + abs(a[1] - b[1]) for i, (a, b) in enumerate(zip(points, original)) if i != MOVED)
    if len(points) != 30 or off > 1.5 / scale or others != 0:
        fail("the annotation: %d points, the dragged one %.2f px from where it was dropped, the others up to %.3g px "
             "from the original" % (len(points), off, others))
    if math.hypot(points[MOVED][0] - original[MOVED][0], points[MOVED][1] - original[MOVED][1]) < 5:
        fail("the dragged point was saved where it was before the drag")
    if os.path.dirname(training) != work or os.path.basename(training) != "training.json" or not os.path.exists(training):
        fail("the training set was not saved to its suggested %s" % os.path.join(work, "training.json"))
    saved_set = guilib.read_json(training)
    subjects = saved_set.get("subjects", [])
    if len(subjects) != 2:
        fail("the saved training set has %d subjects, expected 2: %s" % (len(subjects), saved_set))
    if not os.path.exists(model) or guilib.read_json(model).get("kind") != "additive":
        fail("the model was not saved as an additive model at %s" % model)
    # The CLI reads both: the set trains, the model warps.
    guilib.run(mien, "train", training, "--kind", "additive", "--average-duplicates", "-o", os.path.join(work, "cli.json"))
    guilib.run(mien, "synth", "--face", face, "--fcp", annotation, "--model", model, "--emotion", "happy=1",
               "-o", os.path.join(work, "synth.png"))
    print("annotation: point %d %.2f px from the drop, the others unchanged; training set: %d subjects; model: additive"
          % (MOVED, off, len(subjects)))
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
