#!/usr/bin/python3
"""GUI test (issue 12): no completed edit is lost when the app is killed.

Under Xvfb: start `mien` on a copy of the bundled photo without its annotation, place
12 FCPs by clicking (xdotool), SIGKILL the app 0.2 s after the last click, start it
again on the same photo, click "Restore" in the offer, and check all 12 points are
back (the app's layout report says how many are placed; the restored positions are
compared with the clicked ones after a save). Then the same in a read-only photo
folder, where the autosave and the save go to $XDG_STATE_HOME/mien and a banner says so.
The harness (Xvfb, xdotool, the layout report) is guilib.py.
"""
import atexit
import os
import shutil
import stat
import subprocess
import time

import guilib
from guilib import fail

PLACED = 12


def one_case(mien, assets, read_only):
    tag = "read-only" if read_only else "writable"
    work = guilib.work_dir("kill")
    photos = os.path.join(work, "photos")
    os.makedirs(photos)
    photo = os.path.join(photos, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)
    reference = guilib.read_json(os.path.join(assets, "faces", "astronaut.fcp.json"))["points"][:PLACED]
    state = os.path.join(work, "state")
    env = guilib.app_env(work, assets, XDG_STATE_HOME=state)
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
            # Without a private namespace (a chroot) the mount would outlive a failed test.
            atexit.register(subprocess.run, ["umount", photos], stderr=subprocess.DEVNULL, check=False)

    with guilib.GuiApp(mien, [photo], work, tag=tag + "-1", env=env, window_name="face.png") as app:
        layout = app.wait("the app to show " + photo, lambda l: "annotate" in l["views"]
                          or l["texts"]["view"] in ("annotate", "mix"))
        if read_only:
            banner = layout["texts"].get("banner", "")
            if "read-only" not in banner or state not in banner:
                fail("no read-only banner naming the state folder: %r" % banner)
        clicked = guilib.place_points(app, "annotate", reference)
        time.sleep(0.2)
        app.kill()
    print("%s: placed %d points, killed the app 0.2 s after the last click" % (tag, PLACED))

    with guilib.GuiApp(mien, [photo], work, tag=tag + "-2", env=env, window_name="face.png") as app:
        layout = app.wait("the restore offer", lambda l: "modal.restore" in l["items"])
        app.click_item("modal.restore", layout)
        app.wait("%d restored points" % PLACED, lambda l: l["values"]["placed"] == PLACED)
        app.key("ctrl+s")
        saved_dir = photos
        if read_only:
            keys = os.listdir(state + "/mien") if os.path.isdir(state + "/mien") else []
            if len(keys) != 1:
                fail("expected one state subfolder for the photo folder, found %r" % keys)
            saved_dir = os.path.join(state, "mien", keys[0])
        saved = os.path.join(saved_dir, "face.fcp.json")
        app.wait("the save to " + saved, lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved))
        app.quit("ctrl+q")
    points = guilib.read_json(saved)["points"]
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


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool"), private_mounts=True)
