#!/usr/bin/python3
"""GUI test (issue 12): no completed edit is lost when the app is killed.

Under Xvfb: start `mien` on a copy of the bundled photo without its annotation, place
12 FCPs by clicking (xdotool), SIGKILL the app 0.2 s after the last click, start it
again on the same photo, click "Restore" in the offer, and check all 12 points are
back (the app's layout report says how many are placed; the restored positions are
compared with the clicked ones after a save). Then the same in a read-only photo
folder, where the autosave and the save go to $XDG_STATE_HOME/mien and a banner says so.

Exit 77 (CTest SKIP_RETURN_CODE) when xvfb-run or xdotool is missing.
Environment: MIEN (the executable), MIEN_ASSETS (the bundled assets).
"""
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

WINDOW = (1280, 800)
SKIP = 77
PLACED = 12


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


def wait_for(what, predicate, layout_path, timeout=20.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        layout = read_layout(layout_path)
        if layout is not None and predicate(layout):
            return layout
        time.sleep(0.03)
    fail("timed out waiting for " + what + "; last layout: " + json.dumps(read_layout(layout_path))[:800])


def start(mien, photo, work, env, tag):
    layout_path = os.path.join(work, "layout-%s.json" % tag)
    if os.path.exists(layout_path):
        os.remove(layout_path)
    log = open(os.path.join(work, "mien-%s.log" % tag), "w")
    app = subprocess.Popen([mien, photo, "--window-size", "%dx%d" % WINDOW, "--print-layout", layout_path],
                           stdout=log, stderr=subprocess.STDOUT, env=env)
    layout = wait_for("the app to show " + photo, lambda l: "annotate" in l.get("views", {})
                      or l.get("texts", {}).get("view") in ("annotate", "mix"), layout_path)
    wid = run("xdotool", "search", "--sync", "--name", os.path.basename(photo)).split()[0]
    g = dict(line.split("=", 1) for line in run("xdotool", "getwindowgeometry", "--shell", wid).split())
    run("xdotool", "windowfocus", "--sync", wid, check=False)  # no window manager: may be refused
    return app, log, layout_path, (int(g["X"]), int(g["Y"])), layout


def click(origin, x, y):
    run("xdotool", "mousemove", "--sync", str(origin[0] + x), str(origin[1] + y))
    time.sleep(0.03)
    run("xdotool", "click", "1")


def one_case(mien, assets, read_only):
    tag = "read-only" if read_only else "writable"
    work = tempfile.mkdtemp(prefix="mien-gui-kill-")
    photos = os.path.join(work, "photos")
    os.makedirs(photos)
    photo = os.path.join(photos, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)
    with open(os.path.join(assets, "faces", "astronaut.fcp.json")) as f:
        reference = json.load(f)["points"][:PLACED]
    state = os.path.join(work, "state")
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"), XDG_STATE_HOME=state, MIEN_ASSETS=assets)
    if read_only:
        os.chmod(photos, stat.S_IRUSR | stat.S_IXUSR)
        if os.access(photos, os.W_OK):
            # Root ignores permission bits: make the folder a read-only bind mount
            # (main() runs this test in its own mount namespace, so the mount goes away
            # with it even if the test dies).
            os.chmod(photos, 0o755)
            r = subprocess.run(["sh", "-c", 'mount --bind "$0" "$0" && mount -o remount,bind,ro "$0"', photos],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if r.returncode != 0 or os.access(photos, os.W_OK):
                shutil.rmtree(work, ignore_errors=True)
                return "SKIPPED (cannot make a read-only folder here: %s)" % r.stdout.strip()

    app, log, layout_path, origin, layout = start(mien, photo, work, env, tag + "-1")
    try:
        if read_only:
            banner = layout.get("texts", {}).get("banner", "")
            if "read-only" not in banner or state not in banner:
                fail("no read-only banner naming the state folder: %r" % banner)
        view = layout["views"]["annotate"]
        ox, oy = view["image_origin"]
        scale = view["scale"]
        clicked = []
        for i, (x, y) in enumerate(reference):
            sx, sy = round(ox + x * scale), round(oy + y * scale)
            clicked.append(((sx - ox) / scale, (sy - oy) / scale))
            click(origin, sx, sy)
            wait_for("point %d" % i, lambda l, n=i + 1: l["values"]["placed"] == n, layout_path)
        time.sleep(0.2)
        app.send_signal(signal.SIGKILL)
        app.wait(timeout=10)
    finally:
        if app.poll() is None:
            app.kill()
        log.close()
    print("%s: placed %d points, killed the app 0.2 s after the last click" % (tag, PLACED))

    app, log, layout_path, origin, layout = start(mien, photo, work, env, tag + "-2")
    try:
        layout = wait_for("the restore offer", lambda l: "modal.restore" in l.get("items", {}), layout_path)
        x, y, w, h = layout["items"]["modal.restore"]
        click(origin, round(x + w / 2), round(y + h / 2))
        layout = wait_for("%d restored points" % PLACED, lambda l: l["values"]["placed"] == PLACED, layout_path)
        run("xdotool", "key", "ctrl+s")
        saved_dir = photos
        if read_only:
            keys = [d for d in os.listdir(state + "/mien")] if os.path.isdir(state + "/mien") else []
            if len(keys) != 1:
                fail("expected one state subfolder for the photo folder, found %r" % keys)
            saved_dir = os.path.join(state, "mien", keys[0])
        saved = os.path.join(saved_dir, "face.fcp.json")
        wait_for("the save to " + saved, lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved), layout_path)
        run("xdotool", "key", "ctrl+q")
        if app.wait(timeout=20) != 0:
            fail("the app did not quit cleanly after saving")
    finally:
        if app.poll() is None:
            app.kill()
        log.close()
    with open(saved) as f:
        points = json.load(f)["points"]
    if len(points) != PLACED:
        fail("%s: saved %d points after the restore, expected %d" % (tag, len(points), PLACED))
    worst = max(abs(p[0] - c[0]) + abs(p[1] - c[1]) for p, c in zip(points, clicked))
    if worst > 1e-3:
        fail("%s: restored points differ from the clicks by up to %.4f px" % (tag, worst))
    if read_only and sorted(os.listdir(photos)) != ["face.png"]:
        fail("something was written into the read-only folder: %r" % os.listdir(photos))
    if read_only:
        subprocess.run(["umount", photos], check=False)
    os.chmod(photos, 0o755)
    shutil.rmtree(work, ignore_errors=True)
    return "restored all %d points (max %.4f px from the clicks)%s" % (
        PLACED, worst, ", saved to the state folder" if read_only else "")


def inner(mien, assets):
    for read_only in (False, True):
        print(("read-only folder: " if read_only else "writable folder: ") + one_case(mien, assets, read_only))
    print("PASS")


def main():
    mien = os.environ.get("MIEN") or (sys.argv[1] if len(sys.argv) > 1 else None)
    assets = os.environ.get("MIEN_ASSETS")
    if not mien or not assets:
        fail("set MIEN and MIEN_ASSETS")
    for tool in ("xvfb-run", "xdotool"):
        if shutil.which(tool) is None:
            skip(tool + " is not installed (Debian: xvfb, xdotool)")
    if "--inner" in sys.argv:
        inner(mien, assets)
        return
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 %dx%dx24" % WINDOW, sys.executable, __file__, "--inner"]
    if os.geteuid() == 0 and shutil.which("unshare"):
        cmd = ["unshare", "-m", "--propagation", "private"] + cmd  # a private mount namespace (see one_case)
    r = subprocess.run(cmd, env=dict(os.environ, MIEN=mien, MIEN_ASSETS=assets))
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
