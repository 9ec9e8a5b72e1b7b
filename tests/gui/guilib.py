"""The harness every GUI test shares: Xvfb, the app, xdotool, screenshots, waiting.

A GUI test is a script that calls `guilib.main(__file__, inner)`: main() checks the
tools (exit 77, CTest's SKIP_RETURN_CODE, when one is missing), reads MIEN (the
executable) and MIEN_ASSETS (the bundled assets) from the environment, and re-runs the
script under `xvfb-run` with `--inner`, where it calls inner(mien, assets).

Inside, `GuiApp` starts the app with `--print-layout` (the app writes where each image
view and named widget is, and a few values: see docs/app.md) and drives it as a user
would: clicks and keys through xdotool, aimed with that layout. The layout is only used
to aim and to wait; every action goes through the real UI.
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
# The repository root (tests/gui/..): data/london and assets/ live there.
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def skip(reason):
    print("SKIPPED: " + reason)
    sys.exit(SKIP)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(*cmd, check=True, timeout=60):
    """Runs a command, returns its stdout; fails the test when it fails (check)."""
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        fail("%s did not finish in %d s" % (" ".join(cmd), timeout))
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
    """Polls the layout file until predicate(layout) holds; returns that layout. A
    predicate that looks up something not reported yet (KeyError) is simply not met."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        layout = read_layout(layout_path)
        if layout is not None:
            try:
                if predicate(layout):
                    return layout
            except (KeyError, TypeError, IndexError):
                pass
        time.sleep(0.04)
    fail("timed out waiting for " + what + "; last layout: " + json.dumps(read_layout(layout_path))[:800])


def wait_for_file(what, path, timeout=20.0, predicate=None):
    """Waits until `path` exists (and predicate(path) holds, when given)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if os.path.exists(path) and (predicate is None or predicate(path)):
            return path
        time.sleep(0.05)
    fail("timed out waiting for %s (%s)" % (what, path))


def centre(rect, origin=(0, 0)):
    x, y, w, h = rect
    return (origin[0] + round(x + w / 2), origin[1] + round(y + h / 2))


def screenshot(path):
    """The whole X screen as a PNG (ImageMagick's import)."""
    run("import", "-window", "root", path)
    return path


def crop_rgb(png, x, y, w, h):
    """Raw RGB bytes of a rectangle of a PNG (ImageMagick; no Python imaging needed)."""
    out = subprocess.run(["convert", png, "-crop", "%dx%d+%d+%d" % (w, h, x, y), "+repage", "-depth", "8", "rgb:-"],
                         stdout=subprocess.PIPE, check=True).stdout
    if len(out) != w * h * 3:
        fail("crop of %s gave %d bytes, expected %d" % (png, len(out), w * h * 3))
    return out


def mean_abs_diff(a, b):
    return sum(abs(p - q) for p, q in zip(a, b)) / max(1, len(a))


def image_size(png):
    w, h = run("identify", "-format", "%w %h", png).split()
    return int(w), int(h)


def view_rect(view, x0, y0, x1, y1, origin=(0, 0)):
    """The screen rectangle (x, y, w, h) of image pixels [x0, x1) x [y0, y1) in an image
    view of the layout report."""
    ox, oy = view["image_origin"]
    s = view["scale"]
    return (origin[0] + int(ox + x0 * s), origin[1] + int(oy + y0 * s),
            max(1, int((x1 - x0) * s)), max(1, int((y1 - y0) * s)))


def read_json(path):
    with open(path) as f:
        return json.load(f)


def work_dir(prefix):
    return tempfile.mkdtemp(prefix="mien-gui-%s-" % prefix)


def app_env(work, assets, **extra):
    """The app's environment: settings and recent files in a throwaway folder."""
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"), MIEN_ASSETS=assets)
    env.update(extra)
    return env


def london_points(subject, expression, source="dlib"):
    """The 30 FCPs of a London Set photo from data/london/fcp30.csv."""
    import csv
    with open(os.path.join(ROOT, "data", "london", "fcp30.csv")) as f:
        for row in csv.DictReader(f):
            if row["subject"] == subject and row["expression"] == expression and row["source"] == source:
                return [[float(row["x%d" % i]), float(row["y%d" % i])] for i in range(30)]
    fail("data/london/fcp30.csv has no %s %s row for subject %s" % (source, expression, subject))


def london_face(work, subject, expression, annotate=True):
    """Copies data/london/images/<subject>_<expression>.jpg into `work`, with its FCP30
    annotation beside it (<name>.fcp.json, from fcp30.csv's dlib rows) unless not
    `annotate`. Returns the copied photo's path."""
    name = "%s_%s" % (subject, expression)
    photo = os.path.join(work, name + ".jpg")
    shutil.copy(os.path.join(ROOT, "data", "london", "images", name + ".jpg"), photo)
    if annotate:
        with open(os.path.join(work, name + ".fcp.json"), "w") as f:
            json.dump({"format": "mien-annotation", "version": 1, "schema": "fcp30", "image": name + ".jpg",
                       "placed": 30, "points": london_points(subject, expression)}, f)
    return photo


class GuiApp:
    """One run of the app under the test's Xvfb, with its layout report.

        with GuiApp(mien, [photo, "--view", "mix"], work, env=app_env(work, assets)) as app:
            layout = app.wait("the mix view", lambda l: l["texts"]["view"] == "mix")
            app.click_item("tab.train")
            app.key("ctrl+s")
            app.quit()
    """

    def __init__(self, mien, args, work, tag="app", env=None, window=WINDOW, window_name="mien", wait_window=True):
        self.work = work
        self.window = window
        self.layout_path = os.path.join(work, "layout-%s.json" % tag)
        if os.path.exists(self.layout_path):
            os.remove(self.layout_path)
        self.log_path = os.path.join(work, "mien-%s.log" % tag)
        self._log = open(self.log_path, "w")
        cmd = [mien] + list(args) + ["--window-size", "%dx%d" % window, "--print-layout", self.layout_path]
        self.proc = subprocess.Popen(cmd, stdout=self._log, stderr=subprocess.STDOUT, env=env)
        self.origin = (0, 0)
        self.window_id = None
        if wait_window:
            self.wait("the first frame", lambda l: "view" in l["texts"])
            self.find_window(window_name)

    # ---- lifetime
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=10)
        if not self._log.closed:
            self._log.close()

    def quit(self, keys="ctrl+q", timeout=20, expect_code=0):
        """Presses `keys` (None: none, the app quits by itself) and waits for the exit."""
        if keys:
            self.key(keys)
        try:
            code = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            fail("the app did not quit (%s); log:\n%s" % (keys, self.log_text()[-2000:]))
        if expect_code is not None and code != expect_code:
            fail("the app exited with %d (expected %d); log:\n%s" % (code, expect_code, self.log_text()[-2000:]))
        return code

    def kill(self, sig=None):
        import signal
        self.proc.send_signal(sig if sig is not None else signal.SIGKILL)
        self.proc.wait(timeout=10)

    def running(self):
        return self.proc.poll() is None

    def log_text(self):
        self._log.flush()
        with open(self.log_path) as f:
            return f.read()

    # ---- the layout report
    def layout(self):
        return read_layout(self.layout_path)

    def wait(self, what, predicate, timeout=20.0):
        if not self.running():
            fail("the app exited (%s) before %s; log:\n%s" % (self.proc.returncode, what, self.log_text()[-2000:]))
        return wait_for(what, predicate, self.layout_path, timeout)

    def value(self, name):
        return self.layout()["values"][name]

    def text(self, name):
        return self.layout()["texts"].get(name, "")

    # ---- the window
    def find_window(self, name):
        """The X window's id and position (no window manager: usually 0, 0)."""
        self.window_id = run("xdotool", "search", "--sync", "--name", name).split()[0]
        g = dict(line.split("=", 1) for line in run("xdotool", "getwindowgeometry", "--shell", self.window_id).split())
        self.origin = (int(g["X"]), int(g["Y"]))
        run("xdotool", "windowfocus", "--sync", self.window_id, check=False)  # no window manager: may be refused
        return self.window_id

    # ---- input, in window coordinates (the layout's)
    def move(self, x, y, sync=True):
        args = ["xdotool", "mousemove"] + (["--sync"] if sync else []) + [str(self.origin[0] + round(x)),
                                                                          str(self.origin[1] + round(y))]
        run(*args)

    def click(self, x, y, button=1, settle=0.03, hold=0.08):
        """Press and release with `hold` seconds between: Dear ImGui 1.86 reads the
        button's state once per frame, so a press and release within one slow frame
        (a large photo, a loaded machine) would be no click at all."""
        self.move(x, y)
        time.sleep(settle)
        run("xdotool", "mousedown", str(button))
        time.sleep(hold)
        run("xdotool", "mouseup", str(button))

    def item_rect(self, name, timeout=20.0):
        """The named widget's rectangle once it has stopped moving: a popup appears
        where ImGui first puts it and is centred (and resized) over the next frames."""
        deadline = time.time() + timeout
        last = None
        while time.time() < deadline:
            rect = self.wait("the widget " + name, lambda l: name in l["items"], timeout)["items"][name]
            if rect == last:
                return rect
            last = rect
            time.sleep(0.15)
        fail("the widget %s kept moving" % name)

    def click_item(self, name, layout=None, button=1):
        """Clicks the centre of the named widget of the layout report (`layout`: aim
        with that report instead of waiting for the widget to settle)."""
        rect = layout["items"][name] if layout is not None else self.item_rect(name)
        self.click(*centre(rect), button=button, settle=0.05)

    def drag(self, x0, y0, x1, y1, steps=20, pause=0.02):
        self.move(x0, y0)
        time.sleep(0.05)
        run("xdotool", "mousedown", "1")
        for k in range(1, steps + 1):
            self.move(x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps, sync=False)
            time.sleep(pause)
        time.sleep(0.1)
        run("xdotool", "mouseup", "1")

    def key(self, *keys):
        run("xdotool", "key", *keys)

    def mouse_away(self):
        """Parks the cursor in the window's bottom-left corner (no hover highlight)."""
        self.move(5, self.window[1] - 5, sync=False)

    def screenshot(self, path, settle=0.6):
        """The screen, after `settle` seconds for the last frame to reach it."""
        time.sleep(settle)
        return screenshot(path)


def place_points(app, view_name, points):
    """Clicks each of `points` (image pixels) in the named image view, one at a time,
    waiting for each to be placed. Returns the image points under the clicked screen
    pixels (a click lands on a whole pixel), each in the view it was clicked in."""
    start = int(app.layout()["values"]["placed"])
    clicked = []
    for i, (x, y) in enumerate(points):
        # The view of the frame that placed the last point: the app may zoom on its
        # own between points (to a crowded region), so each click is aimed afresh.
        view = app.layout()["views"][view_name]
        ox, oy = view["image_origin"]
        scale = view["scale"]
        sx, sy = round(ox + x * scale), round(oy + y * scale)
        clicked.append(((sx - ox) / scale, (sy - oy) / scale))
        app.click(sx, sy)
        app.wait("point %d to be placed" % (start + i), lambda l, n=start + i + 1: l["values"]["placed"] == n)
    return clicked


def main(script, inner, tools=("xvfb-run", "xdotool", "import", "convert"), window=WINDOW, private_mounts=False):
    """The test's entry point: skip without the tools, else run inner(mien, assets)
    under its own Xvfb. `private_mounts`: run in a private mount namespace when root
    (a test that bind-mounts a folder read-only; the mount dies with the test)."""
    mien = os.environ.get("MIEN") or (sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] != "--inner" else None)
    assets = os.environ.get("MIEN_ASSETS")
    if not mien or not assets:
        fail("set MIEN and MIEN_ASSETS")
    for tool in tools:
        if shutil.which(tool) is None:
            skip(tool + " is not installed (Debian: xvfb, xdotool, imagemagick)")
    if "--inner" in sys.argv:
        run_inner_recording_rc(inner, mien, assets)
        return
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 %dx%dx24" % window, sys.executable, os.path.abspath(script), "--inner"]
    if private_mounts and os.geteuid() == 0 and shutil.which("unshare"):
        # In a chroot (a fresh machine made with debootstrap) "/" is no mount point and
        # unshare cannot make it private: then the test runs in the host's namespace and
        # undoes its own mounts (or skips the part that needs one).
        probe = subprocess.run(["unshare", "-m", "--propagation", "private", "true"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if probe.returncode == 0:
            cmd = ["unshare", "-m", "--propagation", "private"] + cmd
        else:
            print("note: no private mount namespace here (unshare failed); mounts are undone by the test")
    with tempfile.NamedTemporaryFile(prefix="mien-gui-rc-", delete=False) as f:
        rc_file = f.name
    try:
        r = subprocess.run(cmd, env=dict(os.environ, MIEN=mien, MIEN_ASSETS=assets, MIEN_GUI_RC_FILE=rc_file))
        with open(rc_file) as f:
            recorded = f.read().strip()
    finally:
        os.unlink(rc_file)
    if recorded and int(recorded) != r.returncode:
        # xvfb-run exits 5 when it cannot remove its temporary directory after the test
        # ("problem while cleaning up temporary directory", seen on a loaded machine):
        # that says nothing about the test, whose own result was recorded.
        print("note: xvfb-run exited %d after the test exited %d; the test's result stands" % (r.returncode, int(recorded)))
        sys.exit(int(recorded))
    sys.exit(r.returncode)


def run_inner_recording_rc(inner, mien, assets):
    """Runs the test under Xvfb and writes its exit code where main() reads it, so that
    xvfb-run's own exit code (its cleanup) cannot replace the test's. Killed by a signal,
    nothing is written and xvfb-run's code is the result."""
    code = 1
    try:
        inner(mien, assets)
        code = 0
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        raise
    finally:
        rc_file = os.environ.get("MIEN_GUI_RC_FILE")
        if rc_file:
            with open(rc_file, "w") as f:
                f.write("%d\n" % code)
