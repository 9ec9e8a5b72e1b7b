#!/usr/bin/python3
"""GUI test (issue 13 item 4): the rough edges of the window, at 1280x800 and 640x400.

Under Xvfb, as a user:
  1. 1280x800, a copy of the bundled photo without annotation: place the 18 brow and
     eye points by clicks; the next point (mouth.L.corner) lies where the points crowd,
     so the view zooms to the mouth on its own (the scale grows, the mouth fills the
     view); place the 12 mouth points by clicks in the zoomed view, and the view fits
     again. While the cursor is on a mouth point the name label lies beside the cursor,
     covering neither it nor any placed point. Ctrl+S: the 30 saved points are where
     they were clicked (to 1e-3 px), the status bar says 30/30.
  2. View > Point numbers and Contour lines (by script): the pixels around the brows
     change in a screenshot (numbers and lines drawn), the image corners do not.
  3. 640x400: the photo is visible (at least 250 px of it on screen, and the crop of
     the screen is the photo); a long status message is cut with "..." and its box
     does not reach the statistics'; Ctrl+B hides the side panel (the image area
     grows to nearly the window's width) and the toolbar's arrow shows it again.
The harness is guilib.py.
"""
import os
import shutil

import guilib
from guilib import fail


def overlaps(a, b):
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    return ax < bx + bw and bx < ax + aw and ay < by + bh and by < ay + ah


def place_and_zoom(mien, assets, work):
    photo = os.path.join(work, "face.jpg")
    shutil.copy(os.path.join(assets, "faces", "london_011.jpg"), photo)
    reference = guilib.read_json(os.path.join(assets, "faces", "london_011.fcp.json"))["points"]
    with guilib.GuiApp(mien, [photo, "--no-autosave-prompt", "--no-autosave"], work, tag="place",
                       env=guilib.app_env(work, assets), window_name="face.jpg") as app:
        layout = app.wait("the annotate view", lambda l: l["texts"]["view"] == "annotate" and "annotate" in l["views"])
        fit_scale = layout["views"]["annotate"]["scale"]
        clicked = guilib.place_points(app, "annotate", reference[:18])
        layout = app.wait("the zoom to the mouth", lambda l: l["values"]["annotate.auto_zoomed"] == 1)
        view = layout["views"]["annotate"]
        zoom = view["scale"] / fit_scale
        # The mouth box (its 12 points) on screen, inside the viewport and large.
        mouth = reference[18:30]
        xs = [view["image_origin"][0] + p[0] * view["scale"] for p in mouth]
        ys = [view["image_origin"][1] + p[1] * view["scale"] for p in mouth]
        vx, vy, vw, vh = view["viewport"]
        if zoom < 2.0:
            fail("the view zoomed only %.2fx for the mouth" % zoom)
        if min(xs) < vx or max(xs) > vx + vw or min(ys) < vy or max(ys) > vy + vh:
            fail("the zoomed view does not show the whole mouth")
        print("after 18 points: zoomed %.1fx to the mouth (%.0f px wide on screen)" % (zoom, max(xs) - min(xs)))
        # The label by a mouth point: hover the upper lip's middle once it is placed.
        clicked += guilib.place_points(app, "annotate", reference[18:21])
        layout = app.layout()
        view = layout["views"]["annotate"]
        cx = round(view["image_origin"][0] + reference[20][0] * view["scale"])
        cy = round(view["image_origin"][1] + reference[20][1] * view["scale"])
        app.move(cx, cy)
        layout = app.wait("the hover label", lambda l: "annotate.label" in l["items"]
                          and l["texts"]["next_point"] == "lip.upper.R")
        label = layout["items"]["annotate.label"]
        placed_on_screen = [(view["image_origin"][0] + p[0] * view["scale"], view["image_origin"][1] + p[1] * view["scale"])
                            for p in reference[:21]]
        covered = [i for i, (x, y) in enumerate(placed_on_screen) if overlaps(label, (x - 3, y - 3, 6, 6))]
        if overlaps(label, (cx - 3, cy - 3, 6, 6)) or covered:
            fail("the hover label %r covers the cursor or points %r" % (label, covered))
        print("hover label at %r: covers neither the cursor nor a placed point" % (label,))
        clicked += guilib.place_points(app, "annotate", reference[21:30])
        layout = app.wait("the view to fit again", lambda l: l["values"]["annotate.auto_zoomed"] == 0
                          and abs(l["views"]["annotate"]["scale"] - fit_scale) < 1e-3)
        if not layout["texts"]["status.statistics"].startswith("points 30/30"):
            fail("the status bar says %r after 30 points" % layout["texts"]["status.statistics"])
        app.key("ctrl+s")
        saved = os.path.join(work, "face.fcp.json")
        app.wait("the save", lambda l: "*" not in l["texts"]["title"] and os.path.exists(saved))
        app.quit("ctrl+q")
    points = guilib.read_json(saved)["points"]
    worst = max(abs(p[0] - c[0]) + abs(p[1] - c[1]) for p, c in zip(points, clicked))
    if len(points) != 30 or worst > 1e-3:
        fail("saved %d points, up to %.4f px from the clicks" % (len(points), worst))
    print("30 points clicked (18 at fit zoom, 12 zoomed), saved within %.4f px of the clicks" % worst)


def numbers_and_contours(mien, assets, work):
    args = ["--view", "annotate", "--no-autosave", "--exec", "wait 20; view.point-numbers; view.contours"]
    with guilib.GuiApp(mien, args, work, tag="labels", env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the annotate view", lambda l: l["texts"]["view"] == "annotate" and "annotate" in l["views"])
        app.mouse_away()
        plain = app.screenshot(os.path.join(work, "plain.png"), settle=0.1)
        layout = app.wait("numbers and contours on", lambda l: l["values"]["view.numbers"] == 1
                          and l["values"]["view.contours"] == 1)
        labelled = app.screenshot(os.path.join(work, "labelled.png"))
        app.quit("ctrl+q")
    ref = guilib.read_json(os.path.join(assets, "faces", "london_011.fcp.json"))["points"]
    view = layout["views"]["annotate"]
    brows = guilib.view_rect(view, min(p[0] for p in ref[:10]) - 5, min(p[1] for p in ref[:10]) - 20,
                             max(p[0] for p in ref[:10]) + 20, max(p[1] for p in ref[:10]) + 5)
    iw, ih = view["image_size"]
    corner = guilib.view_rect(view, 0, 0, 60, 60)
    d_brows = guilib.mean_abs_diff(guilib.crop_rgb(plain, *brows), guilib.crop_rgb(labelled, *brows))
    d_corner = guilib.mean_abs_diff(guilib.crop_rgb(plain, *corner), guilib.crop_rgb(labelled, *corner))
    print("numbers + contours: brows changed by %.2f, image corner by %.2f" % (d_brows, d_corner))
    # Numbers (white on dark boxes) and lines over the brows: a clear change; the
    # corner has neither (0.5: display rounding only).
    if d_brows < 3.0 or d_corner > 0.5:
        fail("numbers/contours: brows %.2f (expected > 3), corner %.2f (expected 0)" % (d_brows, d_corner))


def small_window(mien, assets, work):
    small = (640, 400)
    long_name = os.path.join(work, "a-screenshot-with-a-long-name-" + "x" * 60 + ".png")
    args = ["--view", "annotate", "--no-autosave", "--exec", "app.screenshot " + long_name]
    with guilib.GuiApp(mien, args, work, tag="small", window=small, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the long status message", lambda l: l["texts"]["status"].startswith("screenshot ")
                          and "annotate" in l["views"])
        view = layout["views"]["annotate"]
        shown_w = view["image_size"][0] * view["scale"]
        shown_h = view["image_size"][1] * view["scale"]
        if min(shown_w, shown_h) < 250:
            fail("at 640x400 the photo is shown at only %.0fx%.0f" % (shown_w, shown_h))
        ox, oy = view["image_origin"]
        if ox < 0 or oy < 0 or ox + shown_w > small[0] or oy + shown_h > small[1]:
            fail("at 640x400 the photo leaves the window")
        shown = layout["texts"]["status.shown"]
        if not shown.endswith("...") or len(shown) >= len(layout["texts"]["status"]):
            fail("the long status message is not cut: %r" % shown)
        if overlaps(layout["items"]["status.message"], layout["items"]["status.statistics"]):
            fail("the status message %r overlaps the statistics %r"
                 % (layout["items"]["status.message"], layout["items"]["status.statistics"]))
        app.mouse_away()
        shot = app.screenshot(os.path.join(work, "small.png"))
        print("640x400: photo shown %.0fx%.0f; status cut to %r beside %r" % (shown_w, shown_h, shown,
                                                                        layout["texts"]["status.statistics"]))
        # The screen shows the photo: compared with the photo scaled as shown.
        scaled = os.path.join(work, "scaled.png")
        guilib.run("convert", os.path.join(assets, "faces", "london_011.jpg"), "-resize",
                   "%dx%d!" % (round(shown_w), round(shown_h)), scaled)
        w, h = int(shown_w) - 4, int(shown_h) - 4
        d = guilib.mean_abs_diff(guilib.crop_rgb(shot, int(ox) + 2, int(oy) + 2, w, h),
                                 guilib.crop_rgb(scaled, 2 + int(ox) - round(ox), 2 + int(oy) - round(oy), w, h))
        print("  screen vs the photo scaled: mean difference %.2f" % d)
        if d > 12.0:  # the GL's and ImageMagick's minification differ by a few grey levels
            fail("the image area does not show the photo (mean difference %.2f)" % d)

        before_w = view["viewport"][2]
        app.key("ctrl+b")
        layout = app.wait("the side panel hidden", lambda l: "side" not in l["items"])
        after_w = layout["views"]["annotate"]["viewport"][2]
        if after_w < small[0] - 40 or after_w <= before_w:
            fail("hiding the side panel left the image area %.0f wide (was %.0f)" % (after_w, before_w))
        app.click_item("toolbar.side-panel", layout)
        layout = app.wait("the side panel back", lambda l: "side" in l["items"])
        print("  Ctrl+B: image area %.0f -> %.0f px wide; the toolbar arrow brings the panel back (%.0f px)"
              % (before_w, after_w, layout["items"]["side"][2]))
        app.quit("ctrl+q")


def small_teach(mien, assets, work):
    """Teach at 640x400: each step's paragraph gets at most a quarter of what the header
    leaves (in a box that scrolls), so the figure keeps at least half of the page's
    height; before, step 6's paragraph took the page and its two photos were drawn a
    few pixels high."""
    small = (640, 400)
    args = ["--view", "teach", "--no-autosave", "--exec", "mix.set happy=1; teach.step 1"]
    with guilib.GuiApp(mien, args, work, tag="small-teach", window=small, env=guilib.app_env(work, assets)) as app:
        for step in range(1, 7):
            if step > 1:
                app.key("Next")  # PgDn
            layout = app.wait("Teach step %d" % step, lambda l, s=step: l["texts"].get("view") == "teach"
                              and l["values"].get("teach.step") == s and "teach.figure" in l["items"], timeout=30)
            page, figure = layout["items"]["teach.page"], layout["items"]["teach.figure"]
            print("640x400, Teach step %d: page %.0f px high, figure %.0f px%s" % (
                step, page[3], figure[3], ", the paragraph in a box that scrolls" if "teach.paragraph" in layout["items"]
                else ""))
            if figure[3] < 0.5 * page[3]:
                fail("at 640x400 Teach step %d leaves its figure %.0f of the page's %.0f px" % (step, figure[3], page[3]))
            # Step 3's grid of charts would overlap its own ticks and legends here: one chart instead.
            if step == 3 and layout["values"].get("teach.compact") != 1:
                fail("at 640x400 Teach step 3 draws its whole grid of charts (teach.compact %s)" % layout["values"].get("teach.compact"))
        app.quit("ctrl+q")


def inner(mien, assets):
    work = guilib.work_dir("edges")
    place_and_zoom(mien, assets, work)
    numbers_and_contours(mien, assets, work)
    small_window(mien, assets, work)
    small_teach(mien, assets, work)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
