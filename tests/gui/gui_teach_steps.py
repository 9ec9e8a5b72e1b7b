#!/usr/bin/python3
"""GUI test of the Teach view (issue 14), driven as a teacher would drive it.

Under Xvfb, for each model kind (additive, rbn1, rbn2): start `mien` at 1280x800 in the
Teach view on the bundled default face with that model and a two-emotion mixture on the
sliders, then step through all six steps with the keyboard (PgDn), and back one (PgUp).
At every step check, from a screenshot and the layout report (--print-layout):
  - the step draws: the page differs from the previous step's page;
  - no label is clipped: every label drawn on the page (text width measured by ImGui)
    fits the box the layout gave it, and that box lies inside the page.
Presenter mode (large text) is stepped through once more for the additive model with
the same checks.

The harness (Xvfb, xdotool, screenshots, the layout report) is guilib.py.
"""
import os
import shutil
import time

import guilib
from guilib import fail

# A label's text may be this much wider than its box (points): float rounding of the
# measured widths only; anything more shows as cut-off or overlapping text.
WIDTH_SLACK = 0.5


def check_labels(layout, where):
    """Every label fits its box and its box lies inside the page. Returns the count."""
    page = layout["items"]["teach.page"]
    px, py, pw, ph = page
    labels = layout.get("labels", [])
    if not labels:
        fail(where + ": no labels reported")
    bad = []
    for l in labels:
        x, y, w, h = l["box"]
        if l["text_w"] > w + WIDTH_SLACK:
            bad.append("'%s' is %.1f wide in a %.1f box" % (l["text"], l["text_w"], w))
        # Inside the page (ImGui clips there): half a point of slack for rounding.
        if x < px - 0.5 or y < py - 0.5 or x + w > px + pw + 0.5 or y + h > py + ph + 0.5:
            bad.append("'%s' box (%.0f, %.0f, %.0f x %.0f) leaves the page (%.0f, %.0f, %.0f x %.0f)"
                       % (l["text"], x, y, w, h, px, py, pw, ph))
    if bad:
        fail(where + ": %d clipped label(s):\n  " % len(bad) + "\n  ".join(bad[:20]))
    return len(labels)


def walk(mien, assets, work, model, presenter):
    tag = model + (" presenter" if presenter else "")
    exported = os.path.join(work, "export-%s.png" % model)
    script = ("model.load %s; mix.set happy=0.8,surprised=0.5; teach.step 4; teach.export %s; teach.step 1"
              % (os.path.join(assets, "models", model + ".json"), exported))
    if presenter:
        script += "; teach.presenter"
    args = ["--no-autosave-prompt", "--no-autosave", "--view", "teach", "--exec", script]
    with guilib.GuiApp(mien, args, work, tag=tag.replace(" ", "-"), env=guilib.app_env(work, assets)) as app:
        app.wait(tag + ": the teach view at step 1 with the model",
                 lambda l: l["texts"]["view"] == "teach" and l["values"]["teach.step"] == 1
                 and l["values"]["mix.surprised"] == 0.5 and l["values"]["teach.presenter"] == (1 if presenter else 0)
                 and any(t["text"].startswith("model: %s.json (%s)" % (model, model)) for t in l["labels"]),
                 timeout=30)
        app.mouse_away()
        previous = None
        shots = {}
        for step in range(1, 7):
            app.wait("%s: step %d" % (tag, step), lambda l, s=step: l["values"]["teach.step"] == s, timeout=30)
            time.sleep(0.8)  # let the frame with this step reach the screen
            layout = app.layout()
            n = check_labels(layout, "%s step %d" % (tag, step))
            shot = guilib.screenshot(os.path.join(work, "%s-step%d.png" % (tag.replace(" ", "-"), step)))
            x, y, w, h = (round(v) for v in layout["items"]["teach.page"])
            page = guilib.crop_rgb(shot, app.origin[0] + x, app.origin[1] + y, w, h)
            shots[step] = page
            if previous is not None:
                d = guilib.mean_abs_diff(page, previous)
                # Different figures: a large mean change; the same page redrawn would be 0.
                if d < 2.0:
                    fail("%s: step %d looks like step %d (mean difference %.2f)" % (tag, step, step - 1, d))
                print("  %s step %d: %d labels fit; page differs from step %d by %.1f" % (tag, step, n, step - 1, d))
            else:
                print("  %s step %d: %d labels fit" % (tag, step, n))
            previous = page
            if step == 6:
                # Pick a triangle with the mouse: a click on the neutral face, left of its
                # centre (a cheek), picks the triangle under it.
                auto = layout["values"]["teach.triangle"]
                fx, fy, fw, fh = layout["items"]["teach.figure"]
                app.click(fx + fw * 0.12, fy + fh * 0.45, settle=0.1)
                picked = app.wait(tag + ": a triangle picked by a click", lambda l: l["values"]["teach.picked"] == 1)
                if picked["values"]["teach.triangle"] == auto:
                    fail(tag + ": the click picked the triangle already shown (%d)" % auto)
                print("  %s step 6: clicked triangle %d (was %d)" % (tag, picked["values"]["teach.triangle"], auto))
                app.mouse_away()
            if step < 6:
                app.key("Next")  # PgDn
        app.key("Prior")  # PgUp: back to step 5
        app.wait(tag + ": back to step 5 with PgUp", lambda l: l["values"]["teach.step"] == 5)
        app.key("Next")
        app.wait(tag + ": step 6 again", lambda l: l["values"]["teach.step"] == 6)
        app.key("Next")  # past the last step: stays on 6
        time.sleep(0.5)
        if app.value("teach.step") != 6:
            fail(tag + ": PgDn on the last step left it")
        app.quit("ctrl+q")
    if not presenter:
        # teach.export wrote the step-4 page alone, at the page size of a slide.
        if not os.path.exists(exported):
            fail(tag + ": teach.export wrote no PNG")
        if guilib.image_size(exported) != (1280, 800):
            fail(tag + ": the exported page is %dx%d, expected 1280x800" % guilib.image_size(exported))
    return shots


def inner(mien, assets):
    work = guilib.work_dir("teach")
    pages = {}
    for model in ("additive", "rbn1", "rbn2"):
        pages[model] = walk(mien, assets, work, model, presenter=False)
    # Step 3 (the network) and step 5 (the displacements) depend on the model.
    for step in (3, 5):
        d = guilib.mean_abs_diff(pages["rbn1"][step], pages["additive"][step])
        if d < 1.0:
            fail("step %d is the same for rbn1 and additive (%.2f)" % (step, d))
    walk(mien, assets, work, "additive", presenter=True)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
