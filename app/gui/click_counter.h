#pragma once
// Double clicks told from the mouse-button events themselves, not from frames. Dear
// ImGui 1.86 looks at the mouse once a frame (its GLFW backend: the button is down in
// a frame if it was pressed since the frame before), so when frames are slow (150-400
// ms on a loaded machine) the two clicks of a double click either fall into one frame
// and count as one click, or lie two frames apart, over its 0.30 s: the file dialog
// then needed a second double click (the new-user walk-through of issue 13). The
// window's mouse-button callback tells this class of every left press (when it was
// polled, where the cursor was); after ImGui's NewFrame, a frame whose events held the
// second press of a pair is marked double-clicked for ImGui (gui.cpp), which the file
// dialog asks of the entry under the cursor.

namespace mien::gui {

class ClickCounter {
 public:
  /// Two presses at most this far apart, as polled, make a double click: ImGui's
  /// 0.30 s plus a slow frame's worth, since a press is seen only when the events are
  /// polled, up to a frame after it happened.
  static constexpr double kMaxSeconds = 0.5;
  /// ... and this close (window pixels; ImGui's io.MouseDoubleClickMaxDist).
  static constexpr double kMaxDistance = 6.0;

  /// A left-button press, polled at `seconds`, the cursor at (x, y).
  void press(double seconds, double x, double y);
  /// Whether the presses since the last call completed a double click; clears it.
  bool take_double_click();

 private:
  bool have_last_ = false;
  double last_seconds_ = 0.0, last_x_ = 0.0, last_y_ = 0.0;
  bool double_click_ = false;
};

}  // namespace mien::gui
