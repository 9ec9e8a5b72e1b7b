#!/usr/bin/python3
"""GUI test (issue 12): the Train panel's progress bar and Cancel, then a training that completes.

Under Xvfb: subject 001's neutral London photo with its FCP30 annotation, the Mix
sliders at happy=1 (on the bundled model), and a training set of 3,000 synthetic
derived samples (distinct emotion vectors in [0, 1]^6, smooth displacements, as
tests/core/synthetic_training.h makes them): large enough that an RBN1 training takes
seconds, here about 4 s on an idle 2-core machine and 10 s at load 15. As a user:
  - in the Train panel, the kind combo is set to rbn1 (sigma becomes the paper's 0.5)
    and "automatic sigma" is unticked, then Train is clicked;
  - the status bar's job shows "Train rbn1" with a fraction that takes several values
    and grows (the bar moves), its message naming the 3000 samples;
  - Cancel is clicked: the job ends as cancelled (the status says so), well before the
    training would have, and nothing was applied: the model is still the bundled one, the
    title has no unsaved model, and Mix at happy=1 gives exactly the points it gave
    before;
  - Train is clicked again and left to finish: the model is "trained rbn1 (unsaved)"
    and Mix's points at happy=1 equal, to the app's 6 printed decimals, those of the
    CLI trained on the same file with the same sigma (`mien train --kind rbn1 --sigma
    paper`, then `mien synth --points-out`): what was applied is that training.
The harness is guilib.py.
"""
import json
import math
import os
import random
import shutil
import time

import guilib
from guilib import fail

SAMPLES = 3000
EMOTIONS = ["happy", "sad", "angry", "fear", "surprised", "disgusted"]


def write_large_set(path, m, seed=12):
    """m derived samples: every slider active (rbn1 uses them all), displacements a
    smooth function of the emotion within 0.05 base (a plausible expression)."""
    rng = random.Random(seed)
    samples = []
    for _ in range(m):
        e = [round(rng.random(), 6) for _ in range(6)]
        d = [0.05 * math.sin(1.0 + 0.3 * k + 2.0 * e[k % 6]) * e[(k // 6) % 6] for k in range(60)]
        samples.append({"emotion": e, "displacement": d, "origin": "authored"})
    with open(path, "w") as f:
        json.dump({"format": "mien-trainingset", "version": 1, "emotions": EMOTIONS, "schema": "fcp30",
                   "description": "%d synthetic samples (gui_train_cancel.py)" % m, "subjects": [],
                   "samples": samples}, f)


def synthesized(app):
    """Mix's synthesized points (the layout prints them with 6 decimals)."""
    layout = app.wait("the mix view at happy=1", lambda l: l["texts"]["view"] == "mix"
                      and l["values"]["mix.happy"] == 1.0 and l["texts"]["mix.synthesized"] != "")
    return [[float(v) for v in p.split(",")] for p in layout["texts"]["mix.synthesized"].split()]


def worst_difference(a, b):
    if len(a) != 30 or len(b) != 30:
        fail("expected 30 synthesized points, got %d and %d" % (len(a), len(b)))
    return max(abs(p[0] - q[0]) + abs(p[1] - q[1]) for p, q in zip(a, b))


def start_training(app):
    """Clicks Train; returns the first layout that shows the training job."""
    app.click_item("train.run")
    return app.wait("the training job in the status bar", lambda l: l["texts"]["job"] == "Train rbn1", timeout=30)


def watch_progress(app, until, timeout):
    """Reads the job's fraction from the layout until until(fractions) holds or the job
    ends; returns the distinct fractions seen, in order, and whether the job still runs."""
    seen = []
    messages = set()

    def check_messages():
        # The worker names the set's size in every message it sets ("kernel matrix
        # (3000 samples)"); the very first frames may show the job before its first one.
        if not any("%d samples" % SAMPLES in m for m in messages):
            fail("no job message names the %d samples: %s" % (SAMPLES, sorted(messages)))

    deadline = time.time() + timeout
    while time.time() < deadline:
        layout = app.layout()
        if layout is not None:
            if "job" not in layout["texts"]:
                check_messages()
                return seen, False
            if layout["texts"].get("job.message"):
                messages.add(layout["texts"]["job.message"])
            f = layout["values"].get("job.fraction")
            if f is not None and (not seen or f != seen[-1]):
                seen.append(f)
            if until(seen):
                check_messages()
                return seen, True
        time.sleep(0.05)
    fail("the training job did not get there in %d s; fractions seen: %s" % (timeout, seen))


def inner(mien, assets):
    work = guilib.work_dir("train-cancel")
    face = guilib.london_face(work, "001", "neutral")
    training = os.path.join(work, "large.json")
    write_large_set(training, SAMPLES)
    # The large set is opened by command (a file dialog is no part of this test).
    args = [face, "--no-autosave-prompt", "--no-autosave", "--exec", "mix.set happy=1; train.open " + training]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        app.wait("the large training set", lambda l: l["texts"]["view"] == "train"
                 and l["values"]["train.usable"] == SAMPLES and "train.run" in l["items"], timeout=60)
        model_before = app.layout()["texts"]["model"]
        if not model_before.endswith("(bundled)"):
            fail("the app did not start on the bundled model: %r" % model_before)
        app.key("F3")
        before = synthesized(app)
        print("before: model %r, mouth corner 18 at %s" % (model_before, before[18]))
        app.key("F2")
        app.wait("the Train view", lambda l: l["texts"]["view"] == "train" and "train.kind" in l["items"])
        # rbn1 from the kind combo (its sigma becomes the paper's 0.5), automatic sigma off.
        app.click_item("train.kind")
        app.click_item("train.kind.rbn1")
        layout = app.wait("rbn1 chosen", lambda l: l["texts"]["train.kind"] == "rbn1" and "train.kind" in l["items"])
        if layout["values"]["train.sigma"] != 0.5:
            fail("choosing rbn1 did not set the paper's sigma 0.5: %s" % layout["values"]["train.sigma"])
        if layout["values"]["train.auto_sigma"] == 1:
            app.click_item("train.auto_sigma")
            app.wait("automatic sigma off", lambda l: l["values"]["train.auto_sigma"] == 0)
        title_start = app.layout()["texts"]["title"]

        # 1. Train, watch the bar move, Cancel.
        started = time.time()
        start_training(app)
        fractions, running = watch_progress(app, lambda seen: len([f for f in seen if 0 < f < 1]) >= 3, timeout=120)
        if not running:
            fail("the training finished before Cancel could be pressed (fractions %s): make the set larger" % fractions)
        moving = [f for f in fractions if 0 < f < 1]
        if any(b < a for a, b in zip(fractions, fractions[1:])):
            fail("the progress fraction went back: %s" % fractions)
        print("progress before Cancel (%.1f s): %s" % (time.time() - started, ", ".join("%.3f" % f for f in moving)))
        pressed = time.time()
        app.click_item("job.cancel")
        app.wait("the job to end after Cancel", lambda l: "job" not in l["texts"], timeout=60)
        stopped = time.time() - pressed
        layout = app.wait("the cancelled status", lambda l: "cancelled" in l["texts"]["status"])
        print("Cancel: the job ended %.2f s after the click; status %r" % (stopped, layout["texts"]["status"]))
        if layout["texts"]["model"] != model_before:
            fail("after Cancel the model is %r, expected the old %r" % (layout["texts"]["model"], model_before))
        if layout["texts"]["title"] != title_start or "model *" in layout["texts"]["title"]:
            fail("after Cancel the title says %r (was %r)" % (layout["texts"]["title"], title_start))
        if "train.notes" in layout["texts"]:
            fail("after Cancel the panel shows a training report: %r" % layout["texts"]["train.notes"])
        app.key("F3")
        after_cancel = synthesized(app)
        if after_cancel != before:
            fail("after Cancel Mix moves the face differently (by up to %.3g px): a model was applied"
                 % worst_difference(after_cancel, before))
        print("after Cancel: model %r, Mix's 30 points at happy=1 unchanged" % layout["texts"]["model"])

        # 2. Train again and let it finish.
        app.key("F2")
        app.wait("the Train view again", lambda l: l["texts"]["view"] == "train" and "train.run" in l["items"])
        started = time.time()
        start_training(app)
        fractions, running = watch_progress(app, lambda seen: False, timeout=200)
        took = time.time() - started
        layout = app.wait("the trained model", lambda l: l["texts"]["model"] == "trained rbn1 (unsaved)")
        print("completed in %.1f s (the cancelled run stopped %.1f s after the click); fractions: %s"
              % (took, stopped, ", ".join("%.3f" % f for f in fractions)))
        if len([f for f in fractions if 0 < f < 1]) < 3 or any(b < a for a, b in zip(fractions, fractions[1:])):
            fail("the completed training's bar did not move forward: %s" % fractions)
        if "trained rbn1 on %d samples" % SAMPLES not in layout["texts"]["status"]:
            fail("the status does not report the training: %r" % layout["texts"]["status"])
        if "model *" not in layout["texts"]["title"]:
            fail("the title does not mark the trained model unsaved: %r" % layout["texts"]["title"])
        app.key("F3")
        trained = synthesized(app)
        if worst_difference(trained, before) < 1.0:
            fail("the trained model moves the face as the bundled one did")
        app.key("ctrl+q")
        app.wait("the unsaved-model question", lambda l: "modal.quit-discard" in l["items"])
        app.click_item("modal.quit-discard")
        app.quit(keys=None)

    # The CLI on the same file, same kind and sigma: the applied model is that training.
    cli_model = os.path.join(work, "cli_model.json")
    guilib.run(mien, "train", training, "--kind", "rbn1", "--sigma", "paper", "--progress", "none", "-o", cli_model,
               timeout=300)
    cli_points_file = os.path.join(work, "cli_points.json")
    guilib.run(mien, "synth", "--face", face, "--fcp", os.path.join(work, "001_neutral.fcp.json"), "--model", cli_model,
               "--emotion", "happy=1", "-o", os.path.join(work, "cli.png"), "--points-out", cli_points_file)
    cli_points = guilib.read_json(cli_points_file)["points"]
    worst = worst_difference(trained, cli_points)
    # The app prints its points with 6 decimals: that rounding is the tolerance.
    if worst > 2e-6:
        fail("the app's trained model differs from the CLI's: points up to %.3g px apart" % worst)
    print("the completed training equals the CLI's (points within %.2g px); the mouth corner moved %.1f px"
          % (worst, math.hypot(trained[18][0] - before[18][0], trained[18][1] - before[18][1])))
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
