#pragma once
// --print-layout FILE: the app writes where things are on screen (window coordinates,
// the same as X11 window coordinates for xdotool): each image view's mapping from
// image pixels to the window, and the rectangles of named widgets. Scripts and the GUI
// test compute their clicks from it and then drive the real UI; nothing in the app
// behaves differently when it is on. Rewritten (atomically) only when it changes, by a
// writer thread: an atomic write is an fsync and a rename, which on this machine's disk
// kept the UI thread waiting 10-50 ms in a frame whose progress text had changed, a
// cost the app does not have without the report (found by the large-photo test's frame
// log and perf sched_switch stacks).

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <imgui.h>

#include "gui/image_view.h"

namespace mien::gui {

class LayoutReport {
 public:
  explicit LayoutReport(std::string path = {});
  ~LayoutReport();  ///< writes what is still pending, then stops the writer
  LayoutReport(const LayoutReport&) = delete;
  LayoutReport& operator=(const LayoutReport&) = delete;
  bool enabled() const { return !path_.empty(); }

  /// Records an image view by name ("annotate", "neutral", "synthesized", "teach").
  void view(const std::string& name, const ImageView& v);
  /// Records the last ImGui item's rectangle under `name`.
  void item(const std::string& name);
  /// Records a screen rectangle under `name` (figures drawn without an ImGui item).
  void rect(const std::string& name, ImVec2 min, ImVec2 size);
  /// Records a drawn label: its text, measured size and the box it had to fit (the GUI
  /// test checks text_w <= box_w and the box inside the window: nothing clipped).
  void label(const std::string& text, ImVec2 text_size, ImVec2 box_min, ImVec2 box_size);
  void value(const std::string& name, double v) { values_[name] = v; }
  void text(const std::string& name, const std::string& v) { texts_[name] = v; }

  /// Writes the file when it differs from the last write; clears for the next frame.
  void end_frame(int window_w, int window_h);

 private:
  struct Rect { float x, y, w, h; };
  std::string path_;
  std::map<std::string, ImageView> views_;
  std::map<std::string, Rect> items_;
  std::map<std::string, double> values_;
  std::map<std::string, std::string> texts_;
  struct Label { std::string text; float w, h; Rect box; };
  std::vector<Label> labels_;
  std::string last_written_;  ///< the last report handed to the writer

  void write_loop();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string pending_;       ///< the newest report not yet written (empty: none)
  bool stop_ = false;
  std::thread writer_;
};

}  // namespace mien::gui
