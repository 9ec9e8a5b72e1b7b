#!/usr/bin/python3
"""GUI test of the Mix view's warp choice (issue 9: the smooth warp in the app).

Under Xvfb: start `mien` on the bundled face in Mix with surprised = 1 (--exec), take a
screenshot with the smooth warp Mix starts in, click "triangles" (the paper's warp),
take another, click "smooth" again and take a third. Then check, inside the synthesized view:
  - the smooth warp changed the face (mean difference over the lower face, where the
    triangle warp's creases and its fixed chin are, above 0.5 level) and nothing in the
    image corners (outside the field's support both warps are the identity);
  - the neutral view did not change;
  - going back to smooth gives the first screenshot back exactly (the choice is a
    pure function of the state, no residue of the triangle rig).
The harness (Xvfb, xdotool, the layout report the clicks are aimed with) is guilib.py.
"""
import os

import guilib
from guilib import fail


def inner(mien, assets):
    work = guilib.work_dir("smooth")
    face = os.path.join(assets, "faces", "london_011.jpg")
    points = guilib.read_json(os.path.join(assets, "faces", "london_011.fcp.json"))["points"]
    args = [face, "--view", "mix", "--no-autosave-prompt", "--exec", "mix.set surprised=1"]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets), window_name="london_011") as app:
        ready = lambda l: (l["texts"]["view"] == "mix" and "synthesized" in l["views"] and "mix.warp.smooth" in l["items"]
                           and l["values"].get("mix.surprised", 0) > 0.99)
        layout = app.wait("the mix view at surprised = 1", ready)
        if layout["texts"].get("mix.warp") != "smooth":
            fail("Mix does not start on the smooth warp: " + str(layout["texts"].get("mix.warp")))
        app.mouse_away()
        smooth = app.screenshot(os.path.join(work, "smooth.png"))
        app.click_item("mix.warp.triangles", layout)
        app.wait("the triangle warp", lambda l: l["texts"].get("mix.warp") == "triangles")
        app.mouse_away()
        triangles = app.screenshot(os.path.join(work, "triangles.png"))
        app.click_item("mix.warp.smooth", layout)
        layout = app.wait("the smooth warp again", lambda l: l["texts"].get("mix.warp") == "smooth")
        app.mouse_away()
        again = app.screenshot(os.path.join(work, "again.png"))
        app.quit("ctrl+q")

    synth, neutral = layout["views"]["synthesized"], layout["views"]["neutral"] if "neutral" in layout["views"] else None
    iw, ih = synth["image_size"]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    # The lower face: from the nose (between the eyes and the mouth) to below the chin.
    lower = guilib.view_rect(synth, min(xs) - 20, (max(ys[:18]) + min(ys[18:])) / 2, max(xs) + 20,
                             min(ih, max(ys) + 0.6 * (max(ys) - min(ys))))
    corner = 60  # image pixels, far outside the face
    corners = [guilib.view_rect(synth, 0, 0, corner, corner), guilib.view_rect(synth, iw - corner, 0, iw, corner),
               guilib.view_rect(synth, 0, ih - corner, corner, ih), guilib.view_rect(synth, iw - corner, ih - corner, iw, ih)]
    crop = lambda png, r: guilib.crop_rgb(png, *r)
    changed = guilib.mean_abs_diff(crop(triangles, lower), crop(smooth, lower))
    print("lower face, triangles vs smooth: mean difference %.2f levels" % changed)
    if changed <= 0.5:
        fail("the smooth warp left the lower face as the triangle warp drew it (mean difference %.2f)" % changed)
    for r in corners:
        if crop(triangles, r) != crop(smooth, r):
            fail("an image corner changed between the warps: %s" % (r,))
    if neutral is not None:
        r = guilib.view_rect(neutral, 0, 0, iw, ih)
        if crop(triangles, r) != crop(smooth, r):
            fail("the neutral view changed with the warp choice")
    whole = guilib.view_rect(synth, 0, 0, iw, ih)
    if crop(smooth, whole) != crop(again, whole):
        fail("back to smooth, the synthesized view differs from the first smooth warp (mean %.3f)"
             % guilib.mean_abs_diff(crop(smooth, whole), crop(again, whole)))
    print("corners unchanged, neutral unchanged, smooth again identical")

    # The script command picks the warp by the CLI's names; a wrong one is a message.
    args = [face, "--view", "mix", "--no-autosave-prompt", "--exec", "mix.warp triangles; mix.warp bilinear"]
    with guilib.GuiApp(mien, args, work, env=guilib.app_env(work, assets), window_name="london_011") as app:
        layout = app.wait("mix.warp bilinear's message", lambda l: "mix.warp" in l["texts"].get("status", ""))
        if layout["texts"].get("mix.warp") != "triangles":
            fail("mix.warp triangles left the warp at " + str(layout["texts"].get("mix.warp")))
        if "triangles or smooth" not in layout["texts"]["status"]:
            fail("mix.warp bilinear says %r" % layout["texts"]["status"])
        print("mix.warp triangles: %s; mix.warp bilinear: %s" % (layout["texts"]["mix.warp"], layout["texts"]["status"]))
        app.kill()  # the message's "Problem" box holds the keys; nothing here is unsaved


if __name__ == "__main__":
    guilib.main(__file__, inner)
