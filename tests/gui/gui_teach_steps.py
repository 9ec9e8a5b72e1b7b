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

Exit 77 (CTest SKIP_RETURN_CODE) when xvfb-run, xdotool or ImageMagick is missing.
Environment: MIEN (the executable), MIEN_ASSETS (the bundled assets).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

WINDOW = (1280, 800)
SKIP = 77
# A label's text may be this much wider than its box (points): float rounding of the
# measured widths only; anything more shows as cut-off or overlapping text.
WIDTH_SLACK = 0.5


def skip(reason):
    print("SKIPPED: " + reason)
    sys.exit(SKIP)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(*cmd, check=True):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if check and r.returncode != 0:
        fail("%s failed (%d): %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return r.stdout


def read_layout(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def wait_for(what, predicate, layout_path, timeout=30.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        layout = read_layout(layout_path)
        if layout is not None:
            try:
                if predicate(layout):
                    return layout
            except (KeyError, TypeError):
                pass
        time.sleep(0.05)
    fail("timed out waiting for " + what + "; last layout: " + json.dumps(read_layout(layout_path))[:800])


def crop_rgb(png, x, y, w, h):
    out = subprocess.run(["convert", png, "-crop", "%dx%d+%d+%d" % (w, h, x, y), "+repage", "-depth", "8", "rgb:-"],
                         stdout=subprocess.PIPE, check=True).stdout
    if len(out) != w * h * 3:
        fail("crop of %s gave %d bytes, expected %d" % (png, len(out), w * h * 3))
    return out


def mean_abs_diff(a, b):
    return sum(abs(p - q) for p, q in zip(a, b)) / max(1, len(a))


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
    layout_path = os.path.join(work, "layout-%s.json" % tag.replace(" ", "-"))
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"), MIEN_ASSETS=assets)
    exported = os.path.join(work, "export-%s.png" % model)
    script = ("model.load %s; mix.set happy=0.8,surprised=0.5; teach.step 4; teach.export %s; teach.step 1"
              % (os.path.join(assets, "models", model + ".json"), exported))
    if presenter:
        script += "; teach.presenter"
    log = open(os.path.join(work, "mien-%s.log" % tag.replace(" ", "-")), "w")
    app = subprocess.Popen([mien, "--window-size", "%dx%d" % WINDOW, "--no-autosave-prompt", "--no-autosave",
                            "--view", "teach", "--print-layout", layout_path, "--exec", script],
                           stdout=log, stderr=subprocess.STDOUT, env=env)
    try:
        layout = wait_for(tag + ": the teach view at step 1 with the model",
                          lambda l: l["texts"]["view"] == "teach" and l["values"]["teach.step"] == 1
                          and l["values"]["mix.surprised"] == 0.5 and l["values"]["teach.presenter"] == (1 if presenter else 0)
                          and any(t["text"].startswith("model: %s.json (%s)" % (model, model)) for t in l["labels"]),
                          layout_path)
        wid = run("xdotool", "search", "--sync", "--name", "mien").split()[0]
        geometry = run("xdotool", "getwindowgeometry", "--shell", wid)
        g = dict(line.split("=", 1) for line in geometry.split())
        origin = (int(g["X"]), int(g["Y"]))
        run("xdotool", "windowfocus", "--sync", wid, check=False)
        run("xdotool", "mousemove", str(origin[0] + 5), str(origin[1] + WINDOW[1] - 5))
        previous = None
        shots = {}
        for step in range(1, 7):
            layout = wait_for("%s: step %d" % (tag, step), lambda l, s=step: l["values"]["teach.step"] == s, layout_path)
            time.sleep(0.8)  # let the frame with this step reach the screen
            layout = read_layout(layout_path)
            n = check_labels(layout, "%s step %d" % (tag, step))
            shot = os.path.join(work, "%s-step%d.png" % (tag.replace(" ", "-"), step))
            run("import", "-window", "root", shot)
            x, y, w, h = (round(v) for v in layout["items"]["teach.page"])
            page = crop_rgb(shot, origin[0] + x, origin[1] + y, w, h)
            shots[step] = page
            if previous is not None:
                d = mean_abs_diff(page, previous)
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
                run("xdotool", "mousemove", "--sync", str(origin[0] + round(fx + fw * 0.12)), str(origin[1] + round(fy + fh * 0.45)))
                time.sleep(0.1)
                run("xdotool", "click", "1")
                picked = wait_for(tag + ": a triangle picked by a click", lambda l: l["values"]["teach.picked"] == 1, layout_path)
                if picked["values"]["teach.triangle"] == auto:
                    fail(tag + ": the click picked the triangle already shown (%d)" % auto)
                print("  %s step 6: clicked triangle %d (was %d)" % (tag, picked["values"]["teach.triangle"], auto))
                run("xdotool", "mousemove", str(origin[0] + 5), str(origin[1] + WINDOW[1] - 5))
            if step < 6:
                run("xdotool", "key", "Next")  # PgDn
        run("xdotool", "key", "Prior")  # PgUp: back to step 5
        wait_for(tag + ": back to step 5 with PgUp", lambda l: l["values"]["teach.step"] == 5, layout_path)
        run("xdotool", "key", "Next")
        wait_for(tag + ": step 6 again", lambda l: l["values"]["teach.step"] == 6, layout_path)
        run("xdotool", "key", "Next")  # past the last step: stays on 6
        time.sleep(0.5)
        if read_layout(layout_path)["values"]["teach.step"] != 6:
            fail(tag + ": PgDn on the last step left it")
        run("xdotool", "key", "ctrl+q")
        try:
            code = app.wait(timeout=20)
        except subprocess.TimeoutExpired:
            fail(tag + ": the app did not quit on Ctrl+Q")
        if code != 0:
            fail(tag + ": the app exited with %d" % code)
    finally:
        if app.poll() is None:
            app.kill()
        log.close()
    if not presenter:
        # teach.export wrote the step-4 page alone, at the page size of a slide.
        if not os.path.exists(exported):
            fail(tag + ": teach.export wrote no PNG")
        size = run("identify", "-format", "%wx%h", exported).strip()
        if size != "1280x800":
            fail(tag + ": the exported page is %s, expected 1280x800" % size)
    return shots


def inner(mien, assets):
    work = tempfile.mkdtemp(prefix="mien-gui-teach-")
    pages = {}
    for model in ("additive", "rbn1", "rbn2"):
        pages[model] = walk(mien, assets, work, model, presenter=False)
    # Step 3 (the network) and step 5 (the displacements) depend on the model.
    for step in (3, 5):
        d = mean_abs_diff(pages["rbn1"][step], pages["additive"][step])
        if d < 1.0:
            fail("step %d is the same for rbn1 and additive (%.2f)" % (step, d))
    walk(mien, assets, work, "additive", presenter=True)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


def main():
    mien = os.environ.get("MIEN") or (sys.argv[1] if len(sys.argv) > 1 else None)
    assets = os.environ.get("MIEN_ASSETS")
    if not mien or not assets:
        fail("set MIEN and MIEN_ASSETS")
    for tool in ("xvfb-run", "xdotool", "import", "convert"):
        if shutil.which(tool) is None:
            skip(tool + " is not installed (Debian: xvfb, xdotool, imagemagick)")
    if "--inner" in sys.argv:
        inner(mien, assets)
        return
    r = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 %dx%dx24" % WINDOW, sys.executable, __file__, "--inner"],
                       env=dict(os.environ, MIEN=mien, MIEN_ASSETS=assets))
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
