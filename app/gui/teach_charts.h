#pragma once
// Drawing helpers for the Teach view's figures: ImGui draw lists only (ImPlot is not
// packaged in Debian 12). Every piece of text goes through label()/tag(), which size
// the box from the text and log (text size, box) for the frame, so the layout report
// and the GUI test can check that no label is clipped.

#include <string>
#include <vector>

#include <imgui.h>

namespace mien::gui::teach {

/// One label drawn this frame: the text's measured size and the box it had to fit.
struct LabelRecord {
  std::string text;
  ImVec2 text_size{0, 0};
  ImVec2 box_min{0, 0};
  ImVec2 box_size{0, 0};
};

/// Labels drawn since the last clear (the page clears it at the start of each frame).
std::vector<LabelRecord>& label_log();

/// Text inside a box: aligned (0 left, 0.5 centre, 1 right) horizontally, centred
/// vertically. The box is what the layout planned; text wider than it is drawn smaller
/// (down to 60 %), and beyond that logged as overflowing, never silently cut.
void label(ImDrawList* draw, ImVec2 box_min, ImVec2 box_size, const std::string& text, ImU32 colour,
           float align_x = 0.0f);
/// A free label at `at` (top-left) on a dark rounded backdrop sized to the text; the
/// backdrop is the logged box, so a tag pushed off the figure shows up as clipped.
/// Returns the backdrop's size.
ImVec2 tag(ImDrawList* draw, ImVec2 at, const std::string& text, ImU32 colour);
/// Same, centred on `at`.
ImVec2 tag_centred(ImDrawList* draw, ImVec2 at, const std::string& text, ImU32 colour);

/// A line with an arrow head of `head` points at b.
void arrow(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 colour, float thickness, float head = 9.0f);

/// Colour maps: t in [0, 1] (sequential, dark blue -> yellow) and s in [-1, 1]
/// (diverging: blue - dark grey - red).
ImU32 sequential(double t);
ImU32 diverging(double s);

/// The colour of emotion i (paper order), the same in every figure.
ImU32 emotion_colour(std::size_t i, int alpha = 255);

/// printf into a std::string.
std::string format(const char* fmt, ...) IM_FMTARGS(1);

/// Maps data coordinates into a screen rectangle (y up on screen).
struct Axes {
  ImVec2 min{0, 0}, max{1, 1};   ///< screen rectangle of the plot area
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  ImVec2 at(double x, double y) const {
    return ImVec2(static_cast<float>(min.x + (x - x0) / (x1 - x0) * (max.x - min.x)),
                  static_cast<float>(max.y - (y - y0) / (y1 - y0) * (max.y - min.y)));
  }
};

/// Frame, grid lines and tick labels for `axes`; the x title under the ticks, the y
/// title above the plot's top-left corner. Needs ~2 text lines of room below and one
/// above the plot rectangle, and `tick_w` to the left for the y ticks.
void draw_axes(ImDrawList* draw, const Axes& axes, int x_ticks, int y_ticks, const char* x_fmt,
               const char* y_fmt, const std::string& x_title, const std::string& y_title, bool fill = true);

}  // namespace mien::gui::teach
