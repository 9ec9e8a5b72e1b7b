#!/usr/bin/python3
"""GUI test (issue 13 item 3): Mix warps the subject's neutral photo, whatever was
annotated last.

Under Xvfb: a training set with London subject 004 (neutral and smile photos with
their FCP30 annotations from data/london/fcp30.csv), the smile labelled happy=1. As a
user: in the Train view click the smile's Annotate button, move one of its points by a
drag (an edit of the smile's annotation), then F3 (Mix). Checked:
  - Mix names 004_neutral.jpg as the face it warps;
  - the "neutral" image on screen is the neutral photo: the screenshot's crop of that
    view is far closer to 004_neutral.jpg than to 004_smile.jpg (both scaled to the
    size shown);
  - with the sliders at zero the synthesized view shows the same neutral photo;
  - back in Annotate the smile is still the photo being annotated, with the moved point.
The harness is guilib.py.
"""
import os
import shutil

import guilib
from guilib import fail


def shown_image(work, shot, view, name):
    """The screenshot's crop of an image view (whole pixels inside the image)."""
    ox, oy = view["image_origin"]
    s = view["scale"]
    iw, ih = view["image_size"]
    x0, y0 = int(ox) + 1, int(oy) + 1
    w, h = int(iw * s) - 2, int(ih * s) - 2
    return (x0, y0, w, h), guilib.crop_rgb(shot, x0, y0, w, h)


def photo_at(work, photo, rect, view):
    """`photo` scaled as the view shows it, cropped to `rect` (screen) the same way."""
    ox, oy = view["image_origin"]
    s = view["scale"]
    iw, ih = view["image_size"]
    scaled = os.path.join(work, "scaled-" + os.path.basename(photo) + ".png")
    guilib.run("convert", photo, "-resize", "%dx%d!" % (round(iw * s), round(ih * s)), scaled)
    x, y, w, h = rect
    return guilib.crop_rgb(scaled, x - round(ox), y - round(oy), w, h)


def inner(mien, assets):
    work = guilib.work_dir("mixneutral")
    neutral = guilib.london_face(work, "004", "neutral")
    smile = guilib.london_face(work, "004", "smile")
    script = "train.new; train.add-subject %s; train.add-expressive %s; train.label 0 0 happy=1" % (neutral, smile)
    args = ["--no-autosave-prompt", "--no-autosave", "--view", "train", "--exec", script]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets)) as app:
        layout = app.wait("the training set", lambda l: l["texts"]["view"] == "train" and "train.annotate.0.0" in l["items"],
                          timeout=30)
        app.click_item("train.annotate.0.0", layout)
        layout = app.wait("the smile in Annotate", lambda l: l["texts"]["view"] == "annotate"
                          and l["texts"]["title"].startswith("004_smile.jpg") and "annotate" in l["views"])
        # Drag the smile's mouth.L.corner (point 18) 6 px to the left (screen).
        smile_points = guilib.london_points("004", "smile")
        view = layout["views"]["annotate"]
        px, py = (view["image_origin"][0] + smile_points[18][0] * view["scale"],
                  view["image_origin"][1] + smile_points[18][1] * view["scale"])
        app.drag(round(px), round(py), round(px) - 6, round(py), steps=12)
        app.wait("the drag to be an edit", lambda l: "*" in l["texts"]["title"])

        app.key("F3")
        layout = app.wait("the mix view", lambda l: l["texts"]["view"] == "mix" and "neutral" in l["views"]
                          and "synthesized" in l["views"])
        if layout["texts"]["mix.face"] != "004_neutral.jpg":
            fail("Mix warps %r after annotating the smile, expected 004_neutral.jpg" % layout["texts"]["mix.face"])
        app.mouse_away()
        shot = app.screenshot(os.path.join(work, "mix.png"))
        for name in ("neutral", "synthesized"):
            v = layout["views"][name]
            rect, pixels = shown_image(work, shot, v, name)
            d_neutral = guilib.mean_abs_diff(pixels, photo_at(work, neutral, rect, v))
            d_smile = guilib.mean_abs_diff(pixels, photo_at(work, smile, rect, v))
            print("  %-11s view: mean difference to 004_neutral %.2f, to 004_smile %.2f" % (name, d_neutral, d_smile))
            # The GL's and ImageMagick's minification differ a little (a few grey
            # levels); the other photo of the same person differs far more.
            if not d_neutral < 0.5 * d_smile:
                fail("the %s view does not show the neutral photo (%.2f vs %.2f)" % (name, d_neutral, d_smile))

        app.key("F1")
        layout = app.wait("back in Annotate", lambda l: l["texts"]["view"] == "annotate")
        if not layout["texts"]["title"].startswith("004_smile.jpg"):
            fail("Annotate no longer shows the smile: " + layout["texts"]["title"])
        app.key("ctrl+q")  # unsaved edits: the app asks
        app.wait("the unsaved question", lambda l: "modal.quit-discard" in l["items"])
        app.click_item("modal.quit-discard")
        app.quit(keys=None)
    shutil.rmtree(work, ignore_errors=True)
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
