#pragma once
// The side panel's width: dragged by the splitter between it and the image area,
// collapsed by View > Side panel (or the toolbar's arrow), and never more than a share
// of the window, so the photo stays visible in a small window (640x400: 256 of 640).

namespace mien::gui {

class App;

struct SidePanelLayout {
  float width = 350.0f;     ///< what the user chose (the splitter), screen points
  bool collapsed = false;

  static constexpr float kMinWidth = 180.0f;
  static constexpr float kMaxShare = 0.4f;   ///< of the window's width

  /// The width the panel gets in a window `window_w` wide: `width` clamped to
  /// [kMinWidth, kMaxShare * window_w] (the share wins in a narrow window), 0 collapsed.
  float effective_width(float window_w) const;
};

/// The splitter right of the side panel, `height` tall: drag it to resize (the width
/// is kept in app.state.side), double-click to collapse. Call between the two children.
void draw_side_splitter(App& app, float height);

}  // namespace mien::gui
