#include "gui/layout_report.h"

#include <nlohmann/json.hpp>

#include "mien/paths.h"

namespace mien::gui {

void LayoutReport::view(const std::string& name, const ImageView& v) {
  if (enabled()) views_[name] = v;
}

void LayoutReport::item(const std::string& name) {
  if (!enabled()) return;
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  items_[name] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void LayoutReport::end_frame(int window_w, int window_h) {
  if (!enabled()) return;
  nlohmann::json j;
  j["format"] = "mien-layout";
  j["window"] = {window_w, window_h};
  for (const auto& [name, v] : views_) {
    const ImVec2 o = v.image_min();
    j["views"][name] = {{"viewport", {v.viewport_min.x, v.viewport_min.y, v.viewport_size.x, v.viewport_size.y}},
                        {"image_origin", {o.x, o.y}},  // window position of image pixel corner (0,0)
                        {"scale", v.scale},            // window points per image pixel
                        {"image_size", {v.image_width, v.image_height}}};
  }
  for (const auto& [name, r] : items_) j["items"][name] = {r.x, r.y, r.w, r.h};
  for (const auto& [name, x] : values_) j["values"][name] = x;
  for (const auto& [name, t] : texts_) j["texts"][name] = t;
  std::string out = j.dump(1) + "\n";
  views_.clear();
  items_.clear();
  values_.clear();
  texts_.clear();
  if (out == last_written_) return;
  try {
    write_file_atomically(path_, out);
    last_written_ = std::move(out);
  } catch (const std::exception&) {
    // A reader holding the file open is no reason to stop: retried next frame.
  }
}

}  // namespace mien::gui
