#!/usr/bin/python3
"""GUI test (issue 13 item 3): training from real labels, then mixing with the result.

Under Xvfb: three London subjects (001, 002, 004), each a neutral photo and a smile
photo with their FCP30 annotations (data/london/fcp30.csv, dlib rows), go into a new
training set, every smile labelled happy=1 (script commands: train.new, add-subject,
add-expressive, train.label; the set is saved as training.json). Then, as a user:
  - the Train panel starts on the documented defaults (additive, automatic sigma) and
    says the three photos with one label are averaged into one sample;
  - a click on Train trains (no refusal), the panel reports the same sentence;
  - F3 opens Mix on subject 001's neutral; it names the five emotions the model was not
    trained on; dragging happy to 1 moves the mouth; Tab, twice, toggles the view twice.
Checked: the synthesized points the app reports equal, to 1e-6 px, those of the CLI
(`mien train --average-duplicates` on the same training.json, then `mien synth
--points-out`), i.e. the GUI combines duplicates as the CLI does; the mouth corners
moved; in screenshots the synthesized mouth changed and the image corners did not.
Quitting with the trained model unsaved asks first (Ctrl+Q opens the question).
The harness is guilib.py.
"""
import json
import os
import shutil

import guilib
from guilib import fail

SUBJECTS = ("001", "002", "004")
SENTENCE = "3 photos labelled happy=1 averaged into one sample"


def inner(mien, assets):
    work = guilib.work_dir("train")
    script = ["train.new"]
    for i, s in enumerate(SUBJECTS):
        neutral = guilib.london_face(work, s, "neutral")
        smile = guilib.london_face(work, s, "smile")
        script += ["train.add-subject " + neutral, "train.add-expressive " + smile, "train.label %d 0 happy=1" % i]
    training = os.path.join(work, "training.json")
    script += ["train.save-as " + training]
    face = os.path.join(work, "001_neutral.jpg")
    args = [face, "--no-autosave-prompt", "--no-autosave", "--view", "train", "--exec", "; ".join(script)]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the training set with three labelled smiles",
                          lambda l: l["texts"]["view"] == "train" and l["values"]["train.usable"] == 3
                          and "train.run" in l["items"], timeout=30)
        if layout["texts"]["train.kind"] != "additive" or layout["values"]["train.auto_sigma"] != 1:
            fail("the Train panel does not start on the documented defaults (additive, automatic sigma): %s, %s"
                 % (layout["texts"]["train.kind"], layout["values"]["train.auto_sigma"]))
        if SENTENCE not in layout["texts"]["train.averaged"]:
            fail("the Train panel does not say the duplicates are averaged: %r" % layout["texts"]["train.averaged"])
        if layout["values"]["train.trained_on"] != 1:
            fail("the Train panel says the model trains on %s samples; the three smiles average into 1"
                 % layout["values"]["train.trained_on"])
        print("Train panel before training: additive, automatic sigma; '%s'; 3 usable samples, 1 after averaging"
              % layout["texts"]["train.averaged"])
        app.click_item("train.run", layout)
        layout = app.wait("the trained model", lambda l: l["texts"]["model"].startswith("trained additive"))
        if SENTENCE not in layout["texts"]["train.notes"]:
            fail("the training report does not name the averaging: %r" % layout["texts"]["train.notes"])
        print("trained: %s; notes: %s" % (layout["texts"]["model"], layout["texts"]["train.notes"]))

        app.key("F3")
        layout = app.wait("the mix view", lambda l: l["texts"]["view"] == "mix" and "synthesized" in l["views"]
                          and "mix.slider.happy" in l["items"])
        if layout["texts"]["mix.face"] != "001_neutral.jpg":
            fail("Mix shows %r, expected 001_neutral.jpg" % layout["texts"]["mix.face"])
        # A model trained on smiles only: the five other sliders would do nothing unexplained.
        inert = layout["texts"].get("mix.inert")
        if inert != "sad, angry, fear, surprised, disgusted":
            fail("Mix's note on the untrained emotions says %r" % inert)
        app.mouse_away()
        before = app.screenshot(os.path.join(work, "before.png"))
        x, y, w, h = layout["items"]["mix.slider.happy"]
        app.drag(x + 3, y + h / 2, x + w + 10, y + h / 2, steps=30)
        layout = app.wait("happy = 1", lambda l: l["values"]["mix.happy"] == 1.0)
        app.mouse_away()
        after = app.screenshot(os.path.join(work, "after.png"))
        layout = app.layout()
        gui_points = [[float(v) for v in p.split(",")] for p in layout["texts"]["mix.synthesized"].split()]
        # Tab toggles the view, every time: after a slider drag ImGui's own tabbing used to
        # turn the next slider into a text field and take the second Tab.
        app.key("Tab")
        app.wait("Tab: the synthesized face alone", lambda l: "neutral" not in l["views"] and "synthesized" in l["views"])
        app.key("Tab")
        app.wait("Tab again: the neutral face alone", lambda l: "synthesized" not in l["views"] and "neutral" in l["views"])

        app.key("ctrl+q")  # the trained model is not saved: the app asks
        app.wait("the unsaved-model question", lambda l: "modal.quit-discard" in l["items"]
                 and "model" in l["texts"].get("unsaved", ""))
        if not app.running():
            fail("Ctrl+Q quit with an unsaved trained model")
        app.click_item("modal.quit-discard")
        app.quit(keys=None)

    # The CLI on the training set the app saved: the same averaging, the same points.
    cli_model = os.path.join(work, "cli_model.json")
    guilib.run(mien, "train", training, "--kind", "additive", "--average-duplicates", "-o", cli_model)
    cli_points_file = os.path.join(work, "cli_points.json")
    guilib.run(mien, "synth", "--face", face, "--fcp", os.path.join(work, "001_neutral.fcp.json"), "--model", cli_model,
               "--emotion", "happy=1", "-o", os.path.join(work, "cli.png"), "--points-out", cli_points_file)
    cli_points = guilib.read_json(cli_points_file)["points"]
    if len(gui_points) != 30 or len(cli_points) != 30:
        fail("expected 30 synthesized points, got %d (app) and %d (CLI)" % (len(gui_points), len(cli_points)))
    # The app prints its points with 6 decimals: that rounding is the tolerance.
    worst = max(abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(gui_points, cli_points))
    if worst > 2e-6:
        fail("the app's synthesized points differ from the CLI's by up to %.3g px" % worst)
    neutral = guilib.london_points("001", "neutral")
    moved = max(abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(gui_points[18:30], neutral[18:30]))
    if moved < 3.0:
        fail("happy=1 moved the mouth by only %.2f px" % moved)
    print("synthesized points: app = CLI within %.2g px; the mouth moved up to %.1f px" % (worst, moved))

    synth = layout["views"]["synthesized"]
    mx0 = min(p[0] for p in neutral[18:30]) - 10
    mx1 = max(p[0] for p in neutral[18:30]) + 10
    my0 = min(p[1] for p in neutral[18:30]) - 10
    my1 = max(p[1] for p in neutral[18:30]) + 10
    iw, ih = synth["image_size"]
    for name, (x0, y0, x1, y1), expect in (("mouth", (mx0, my0, mx1, my1), "changed"),
                                           ("top-left corner", (0, 0, 48, 48), "same"),
                                           ("bottom-right corner", (iw - 48, ih - 48, iw, ih), "same")):
        r = guilib.view_rect(synth, x0, y0, x1, y1)
        d = guilib.mean_abs_diff(guilib.crop_rgb(before, *r), guilib.crop_rgb(after, *r))
        print("  synthesized %-20s mean |after - before| = %.3f (expected %s)" % (name, d, expect))
        # A smile moves the mouth corners several pixels: a clear mean change; the
        # identity part of the warp copies the photo (0.5: display rounding only).
        if expect == "changed" and d < 4.0:
            fail("the synthesized mouth did not change enough (%.3f)" % d)
        if expect == "same" and d > 0.5:
            fail("the synthesized " + name + " changed (%.3f)" % d)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
