#include "gui/layout_report.h"

#include <nlohmann/json.hpp>

#include "mien/paths.h"

namespace mien::gui {

LayoutReport::LayoutReport(std::string path) : path_(std::move(path)) {
  if (enabled()) writer_ = std::thread([this] { write_loop(); });
}

LayoutReport::~LayoutReport() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  writer_.join();
}

void LayoutReport::write_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !pending_.empty(); });
    if (pending_.empty()) return;  // stopping, nothing left to write
    std::string out = std::move(pending_);
    pending_.clear();
    lock.unlock();
    try {
      write_file_atomically(path_, out);
    } catch (const std::exception&) {
      // A reader holding the file open is no reason to stop: the next report retries.
    }
    lock.lock();
  }
}

void LayoutReport::view(const std::string& name, const ImageView& v) {
  if (enabled()) views_[name] = v;
}

void LayoutReport::item(const std::string& name) {
  if (!enabled()) return;
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  items_[name] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void LayoutReport::rect(const std::string& name, ImVec2 min, ImVec2 size) {
  if (enabled()) items_[name] = {min.x, min.y, size.x, size.y};
}

void LayoutReport::label(const std::string& text, ImVec2 text_size, ImVec2 box_min, ImVec2 box_size) {
  if (enabled()) labels_.push_back({text, text_size.x, text_size.y, {box_min.x, box_min.y, box_size.x, box_size.y}});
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
  j["labels"] = nlohmann::json::array();
  for (const Label& l : labels_)
    j["labels"].push_back({{"text", l.text}, {"text_w", l.w}, {"text_h", l.h}, {"box", {l.box.x, l.box.y, l.box.w, l.box.h}}});
  std::string out = j.dump(1) + "\n";
  views_.clear();
  items_.clear();
  values_.clear();
  texts_.clear();
  labels_.clear();
  if (out == last_written_) return;
  last_written_ = out;
  {
    // Only the newest report matters: one the writer has not reached yet is replaced.
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(out);
  }
  wake_.notify_one();
}

}  // namespace mien::gui
