#!/usr/bin/python3
"""GUI test, driven as a user would drive the app.

Under Xvfb: start `mien` on a copy of the bundled photo WITHOUT its annotation, place
all 30 FCPs by synthetic mouse clicks (xdotool), open Mix, drag the "happy" slider,
undo and redo that drag (one drag = one undo step), save with Ctrl+S, quit with Ctrl+Q.
Then check
  - the saved annotation: 30 points, each within half a screen pixel (in image pixels)
    of where it was clicked;
  - screenshots of the window before and after the drag: the synthesized face changed
    around the mouth and did not change in the image corners; the neutral face did not
    change at all.
The app writes its layout (--print-layout): where the image lies on screen and where
each widget is. The test only uses it to aim; every action goes through the real UI.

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
        return None  # not written yet (or being replaced: writes are atomic, so rare)


def wait_for(what, predicate, layout_path, timeout=20.0):
    """Polls the layout file until predicate(layout) holds; returns that layout."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        layout = read_layout(layout_path)
        if layout is not None and predicate(layout):
            return layout
        time.sleep(0.05)
    fail("timed out waiting for " + what + "; last layout: " + json.dumps(read_layout(layout_path))[:800])


def centre(rect, origin):
    x, y, w, h = rect
    return (origin[0] + round(x + w / 2), origin[1] + round(y + h / 2))


def crop_rgb(png, x, y, w, h):
    """Raw RGB bytes of a rectangle of a PNG (ImageMagick; no Python imaging needed)."""
    out = subprocess.run(["convert", png, "-crop", "%dx%d+%d+%d" % (w, h, x, y), "+repage", "-depth", "8", "rgb:-"],
                         stdout=subprocess.PIPE, check=True).stdout
    if len(out) != w * h * 3:
        fail("crop of %s gave %d bytes, expected %d" % (png, len(out), w * h * 3))
    return out


def mean_abs_diff(a, b):
    return sum(abs(p - q) for p, q in zip(a, b)) / max(1, len(a))


def inner(mien, assets):
    work = tempfile.mkdtemp(prefix="mien-gui-test-")
    photo = os.path.join(work, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)  # no annotation beside it
    with open(os.path.join(assets, "faces", "astronaut.fcp.json")) as f:
        reference = json.load(f)["points"]
    if len(reference) != 30:
        fail("bundled annotation has %d points" % len(reference))
    layout_path = os.path.join(work, "layout.json")
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"), MIEN_ASSETS=assets)
    log = open(os.path.join(work, "mien.log"), "w")
    app = subprocess.Popen([mien, photo, "--window-size", "%dx%d" % WINDOW, "--no-autosave-prompt",
                            "--print-layout", layout_path, "--stats"], stdout=log, stderr=subprocess.STDOUT, env=env)
    try:
        layout = wait_for("the annotate view", lambda l: l.get("texts", {}).get("view") == "annotate"
                          and "annotate" in l.get("views", {}), layout_path)
        wid = run("xdotool", "search", "--sync", "--name", "face.png").split()[0]
        geometry = run("xdotool", "getwindowgeometry", "--shell", wid)
        g = dict(line.split("=", 1) for line in geometry.split())
        origin = (int(g["X"]), int(g["Y"]))
        run("xdotool", "windowfocus", "--sync", wid, check=False)  # no window manager: may be refused, harmless

        view = layout["views"]["annotate"]
        ox, oy = view["image_origin"]
        scale = view["scale"]
        clicked = []
        for i, (x, y) in enumerate(reference):
            sx, sy = round(ox + x * scale), round(oy + y * scale)
            clicked.append(((sx - ox) / scale, (sy - oy) / scale))  # the image point under that screen pixel
            run("xdotool", "mousemove", "--sync", str(origin[0] + sx), str(origin[1] + sy))
            time.sleep(0.03)
            run("xdotool", "click", "1")
            wait_for("point %d to be placed" % i, lambda l, n=i + 1: l["values"]["placed"] == n, layout_path)
        print("placed 30 points by clicking")

        run("xdotool", "mousemove", *map(str, centre(layout["items"]["tab.mix"], origin)))
        time.sleep(0.05)
        run("xdotool", "click", "1")
        layout = wait_for("the mix view", lambda l: l["texts"]["view"] == "mix" and "synthesized" in l["views"]
                          and "mix.slider.happy" in l.get("items", {}), layout_path)
        time.sleep(0.5)
        before = os.path.join(work, "before.png")
        run("import", "-window", "root", before)

        # Drag the happy slider from its left end to its right end.
        x, y, w, h = layout["items"]["mix.slider.happy"]
        sy = origin[1] + round(y + h / 2)
        run("xdotool", "mousemove", "--sync", str(origin[0] + round(x + 3)), str(sy))
        time.sleep(0.05)
        run("xdotool", "mousedown", "1")
        steps = 40
        for k in range(1, steps + 1):
            run("xdotool", "mousemove", str(origin[0] + round(x + 3 + (w - 4) * k / steps)), str(sy))
            time.sleep(0.02)
        time.sleep(0.1)
        run("xdotool", "mouseup", "1")
        layout = wait_for("happy = 1", lambda l: l["values"]["mix.happy"] > 0.99, layout_path)
        run("xdotool", "mousemove", str(origin[0] + 5), str(origin[1] + WINDOW[1] - 5))  # no hover highlight
        time.sleep(0.6)
        after = os.path.join(work, "after.png")
        run("import", "-window", "root", after)

        # One drag = one undo step: Ctrl+Z back to 0, Ctrl+Shift+Z to 1 again; the
        # points placed before stay.
        run("xdotool", "key", "ctrl+z")
        wait_for("undo of the drag", lambda l: l["values"]["mix.happy"] == 0 and l["values"]["placed"] == 30, layout_path)
        run("xdotool", "key", "ctrl+shift+z")
        wait_for("redo of the drag", lambda l: l["values"]["mix.happy"] > 0.99, layout_path)

        saved = os.path.join(work, "face.fcp.json")
        if os.path.exists(saved):
            fail("annotation saved before Ctrl+S")
        if "*" not in layout["texts"]["title"]:
            fail("title shows no unsaved marker: " + layout["texts"]["title"])
        run("xdotool", "key", "ctrl+s")
        wait_for("the save", lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved), layout_path)
        run("xdotool", "key", "ctrl+q")
        try:
            code = app.wait(timeout=20)
        except subprocess.TimeoutExpired:
            fail("the app did not quit on Ctrl+Q after saving")
        if code != 0:
            fail("the app exited with %d" % code)
    finally:
        if app.poll() is None:
            app.kill()
        log.close()
    with open(os.path.join(work, "mien.log")) as f:
        stats = [l.strip() for l in f if l.startswith("stats:")]
    for line in stats:
        print("  " + line)

    # The saved annotation.
    with open(saved) as f:
        annotation = json.load(f)
    points = annotation["points"]
    if len(points) != 30:
        fail("saved %d points, expected 30" % len(points))
    # A click lands on a whole screen pixel; the app maps that pixel's position back
    # to the image. Tolerance: float rounding only (the expected value is computed the
    # same way from the same layout).
    worst = max(abs(p[0] - c[0]) + abs(p[1] - c[1]) for p, c in zip(points, clicked))
    if worst > 1e-3:
        fail("saved points differ from the clicked positions by up to %.4f px" % worst)
    far = max(abs(p[0] - r[0]) + abs(p[1] - r[1]) for p, r in zip(points, reference))
    if far > 1.0 / scale + 1e-6:
        fail("saved points are %.3f px from the aimed ones (more than one screen pixel)" % far)
    print("saved annotation: 30 points, max %.4f px from the clicks" % worst)

    # The screenshots: synthesized image changed at the mouth, not in its corners.
    synth = layout["views"]["synthesized"]
    neutral = layout["views"]["neutral"]

    def screen_rect(v, x0, y0, x1, y1):
        ox, oy = v["image_origin"]
        s = v["scale"]
        return (origin[0] + int(ox + x0 * s), origin[1] + int(oy + y0 * s),
                max(1, int((x1 - x0) * s)), max(1, int((y1 - y0) * s)))

    mouth = [reference[i] for i in range(18, 30)]
    mx0 = min(p[0] for p in mouth) - 10
    mx1 = max(p[0] for p in mouth) + 10
    my0 = min(p[1] for p in mouth) - 10
    my1 = max(p[1] for p in mouth) + 10
    iw, ih = synth["image_size"]
    corner = 48  # image pixels: far outside the face ring, where the warp is the identity
    checks = {
        "mouth (synthesized)": (screen_rect(synth, mx0, my0, mx1, my1), "changed"),
        "top-left corner": (screen_rect(synth, 0, 0, corner, corner), "same"),
        "top-right corner": (screen_rect(synth, iw - corner, 0, iw, corner), "same"),
        "bottom-left corner": (screen_rect(synth, 0, ih - corner, corner, ih), "same"),
        "bottom-right corner": (screen_rect(synth, iw - corner, ih - corner, iw, ih), "same"),
        "mouth (neutral)": (screen_rect(neutral, mx0, my0, mx1, my1), "same"),
    }
    for name, (rect, expect) in checks.items():
        d = mean_abs_diff(crop_rgb(before, *rect), crop_rgb(after, *rect))
        print("  %-22s mean |after - before| = %.3f (expected %s)" % (name, d, expect))
        # Changed: a happy mouth moves its corners several pixels, so a clear mean
        # change; same: the identity part of the warp copies the image exactly (GL
        # samples texel centres), 0.5 allows for nothing but display rounding.
        if expect == "changed" and d < 4.0:
            fail(name + " did not change enough (%.3f)" % d)
        if expect == "same" and d > 0.5:
            fail(name + " changed (%.3f)" % d)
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
