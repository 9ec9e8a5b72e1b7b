#!/usr/bin/python3
"""GUI test (issue 13): the UI thread does not wait for the edit journal's disk writes.

Every completed edit goes to the face's edit journal, appended and fdatasync'd (the
crash recovery that gui_kill_restore.py checks). The UI thread used to do that itself,
5-30 ms a click on this machine's disk; the journal's own thread does it now
(app/gui/journal_writer.h). Under Xvfb, with --frame-log: place 12 FCPs on a copy of
the bundled photo by clicking (the photo's folder is under $TMPDIR, on a real disk),
wait until the frame log counts 12 journal records, and check:
  - the writer appended 12 records (frame log column journal_records) and spent time
    on the disk for them (journal_disk_ms);
  - no frame's journal_ms (the UI thread's wall time handing edits over, and any wait
    for the writer) reached 2 ms. A UI thread that still wrote and flushed would show
    the writer's own time there; the test prints both, and says so when the disk is so
    fast that its flushes take under 2 ms and the check cannot tell the two apart;
  - the journal on disk replays (its text format, edit_journal.h) to the 12 clicked
    points, in the order they were clicked.
Harness: guilib.py.
"""
import os
import shutil
import zlib

import guilib
from guilib import fail

PLACED = 12
HANDOFF_LIMIT_MS = 2.0
# Frame log columns (frame_log.h).
INTERVAL, UI_CPU, JOURNAL_MS, JOURNAL_DISK_MS, JOURNAL_RECORDS = 1, 12, 16, 17, 18


def frame_rows(path):
    return [[float(x) for x in line.split()] for line in open(path) if not line.startswith("#")]


def replay(path):
    """The points the journal holds: its base record with every edit applied."""
    lines = open(path).read().split("\n")
    if lines[0] != "mien-journal 1":
        fail("%s does not start with the journal's header: %r" % (path, lines[0]))
    points = None
    for line in lines[1:]:
        if not line:
            continue
        length, crc, payload = line.split(" ", 2)
        if int(length) != len(payload) or int(crc, 16) != zlib.crc32(payload.encode()):
            fail("a damaged record in %s: %r" % (path, line))
        words = payload.split(" ")
        if words[0] == "base":
            values = [float(v) for v in words[2:]]
            points = [values[i:i + 2] for i in range(0, len(values), 2)]
        else:
            count = int(words[1])
            points = (points + [None] * count)[:count]
            for change in words[2:]:
                index, xy = change.split(":")
                points[int(index)] = [float(v) for v in xy.split(",")]
    return points


def inner(mien, assets):
    work = guilib.work_dir("journal")
    photo = os.path.join(work, "face.png")
    shutil.copy(os.path.join(assets, "faces", "astronaut.png"), photo)
    reference = guilib.read_json(os.path.join(assets, "faces", "astronaut.fcp.json"))["points"][:PLACED]
    frames = os.path.join(work, "frames.txt")
    journal = os.path.join(work, "face.fcp.journal")
    env = guilib.app_env(work, assets)
    with guilib.GuiApp(mien, [photo, "--view", "annotate", "--frame-log", frames], work, env=env,
                       window_name="face.png") as app:
        app.wait("the annotate view", lambda l: "annotate" in l["views"])
        clicked = guilib.place_points(app, "annotate", reference)
        # The log is written twice a second: wait for the frames that count the records.
        guilib.wait_for_file("%d journal records in the frame log" % PLACED, frames, timeout=30,
                             predicate=lambda p: sum(r[JOURNAL_RECORDS] for r in frame_rows(p)) >= PLACED)
        app.kill()  # as a crash would: what the journal holds is what the writer wrote
    rows = frame_rows(frames)
    records = int(sum(r[JOURNAL_RECORDS] for r in rows))
    disk = [r[JOURNAL_DISK_MS] for r in rows if r[JOURNAL_DISK_MS] > 0]
    handoff = sorted(r[JOURNAL_MS] for r in rows)
    worst = max(rows, key=lambda r: r[JOURNAL_MS])
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    print("load average %s; %d frames; the writer: %d records, %.1f ms on the disk in all (per frame with work: "
          "max %.1f ms); the UI thread's journal_ms: max %.2f ms (frame %d, interval %.1f ms), p95 %.3f ms"
          % (load, len(rows), records, sum(disk), max(disk) if disk else 0.0, worst[JOURNAL_MS], worst[0],
             worst[INTERVAL], handoff[int(0.95 * (len(handoff) - 1))]))
    if records != PLACED:
        fail("the writer appended %d journal records for %d clicks" % (records, PLACED))
    if not disk:
        fail("the frame log shows no time spent by the journal's writer")
    if worst[JOURNAL_MS] >= HANDOFF_LIMIT_MS:
        fail("a frame's UI thread spent %.2f ms on the edit journal (limit %.0f ms: handing an edit over, not "
             "writing it)" % (worst[JOURNAL_MS], HANDOFF_LIMIT_MS))
    if max(disk) < HANDOFF_LIMIT_MS:
        print("note: this disk flushes a record in under %.0f ms (max %.2f ms): the check above cannot tell a "
              "UI thread that writes from one that hands over" % (HANDOFF_LIMIT_MS, max(disk)))
    points = replay(journal)
    if points is None or len(points) != PLACED:
        fail("the journal replays to %s points, expected %d" % (None if points is None else len(points), PLACED))
    far = max(abs(p[0] - c[0]) + abs(p[1] - c[1]) for p, c in zip(points, clicked))
    if far > 1e-3:
        fail("the journal's points differ from the clicks by up to %.4f px" % far)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS: journal_thread (the journal holds the %d clicked points, max %.4f px away)" % (PLACED, far))


if __name__ == "__main__":
    guilib.main(__file__, inner, tools=("xvfb-run", "xdotool"))
