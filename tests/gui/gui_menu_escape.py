#!/usr/bin/python3
"""GUI test: a menu can always be closed, and fits a small window.

Found by a new-user walk-through: Escape left an open menu open, and at 640x400 the Help
menu's list of commands covered the whole window, its own title included, so the only
way out was a 3-pixel sliver of the menu bar. Under Xvfb at 640x400, as a user:
  - click Help: the menu opens below its title and ends inside the window;
  - press Escape: it closes;
  - the same for File, and for Help at 1280x800 (the list scrolls in half the window).
The layout report names the open menu ("menu.open") and its window ("menu.<id>.window").
The harness is guilib.py.
"""
import guilib
from guilib import fail


def open_and_escape(app, menu, window):
    layout = app.wait("the menu bar", lambda l: "menu." + menu in l["items"], timeout=30)
    tx, ty, tw, th = layout["items"]["menu." + menu]  # the title, reported while closed
    app.click_item("menu." + menu, layout)
    layout = app.wait("the %s menu to open" % menu, lambda l: l["texts"].get("menu.open") == menu)
    mx, my, mw, mh = layout["items"]["menu.%s.window" % menu]
    print("  %dx%d: %s menu at y %.0f-%.0f, below its title (bottom %.0f)" % (window + (menu, my, my + mh, ty + th)))
    if my < ty + th - 1:
        fail("%dx%d: the %s menu starts at y %.0f, over its own title (bottom %.0f)" % (window + (menu, my, ty + th)))
    if my + mh > window[1] + 0.5:
        fail("%dx%d: the %s menu ends at y %.0f, below the window" % (window + (menu, my + mh)))
    app.key("Escape")
    app.wait("Escape to close the %s menu" % menu, lambda l: "menu.open" not in l["texts"])


def inner(mien, assets):
    work = guilib.work_dir("menuescape")
    for window in ((640, 400), (1280, 800)):
        args = ["--no-autosave-prompt", "--no-autosave"]
        with guilib.GuiApp(mien, args, work, tag="w%d" % window[0], window=window,
                           env=guilib.app_env(work, assets)) as app:
            open_and_escape(app, "help", window)
            open_and_escape(app, "file", window)
            app.quit()
    print("PASS")


if __name__ == "__main__":
    guilib.main(__file__, inner)
