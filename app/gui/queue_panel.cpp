// The face queue on screen: a strip over the photo in Annotate (a tile per face, coloured
// by its state, the open one framed; click to go there), the counter and the queue's
// actions at the top of Annotate's side panel, and the progress of the running
// background job with its Cancel button in the status bar.
#include "gui/queue_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <optional>

#include <glad/gl.h>
#include <imgui.h>

#include "gui/app.h"
#include "gui/chrome.h"

namespace mien::gui {
namespace {

ImU32 state_colour(FaceState s) {
  switch (s) {
    case FaceState::empty: return IM_COL32(90, 90, 100, 255);
    case FaceState::partly: return IM_COL32(230, 170, 60, 255);
    case FaceState::auto_placed: return IM_COL32(90, 160, 240, 255);
    case FaceState::done: return IM_COL32(80, 200, 110, 255);
    case FaceState::reviewed: return IM_COL32(40, 140, 70, 255);
  }
  return IM_COL32(255, 255, 255, 255);
}

/// Uploads the thumbnails that are ready; returns the texture of `photo` (0 while it is made).
unsigned thumbnail_texture(QueueThumbnails& t, const std::filesystem::path& photo) {
  for (auto& [path, image] : t.cache.take_ready()) {
    unsigned id = 0;
    if (!image.empty()) {
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
      glBindTexture(GL_TEXTURE_2D, 0);
      t.sizes[path] = {image.width, image.height};
    }
    t.textures[path] = id;
  }
  auto it = t.textures.find(photo);
  if (it != t.textures.end()) return it->second;
  t.cache.request(photo);
  return 0;
}

}  // namespace

QueueThumbnails::~QueueThumbnails() {
  for (const auto& [path, id] : textures)
    if (id) glDeleteTextures(1, &id);
}

float queue_strip_height(const App& app) { return app.state.queue.empty() ? 0.0f : 64.0f; }

void draw_queue_strip(App& app) {
  FaceQueue& q = app.state.queue;
  if (q.empty()) return;
  const float h = queue_strip_height(app);
  ImGui::BeginChild("queue.strip", ImVec2(0, h), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (!app.thumbnails) app.thumbnails = std::make_unique<QueueThumbnails>();
  const float thumb = 44.0f;  // the thumbnail's box; the cache makes 64 px ones
  const float tile_w = thumb + 96.0f, tile_h = thumb + 4.0f;
  std::optional<std::size_t> go;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const QueueItem& it = q.item(i);
    if (i > 0) ImGui::SameLine(0, 4);
    ImGui::PushID(static_cast<int>(i));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    if (ImGui::InvisibleButton("face", ImVec2(tile_w, tile_h))) go = i;
    const bool open = q.current() == static_cast<int>(i);
    draw->AddRectFilled(at, ImVec2(at.x + tile_w, at.y + tile_h), IM_COL32(36, 36, 42, 255), 3.0f);
    draw->AddRectFilled(at, ImVec2(at.x + 6, at.y + tile_h), state_colour(it.state), 3.0f);
    if (const unsigned tex = thumbnail_texture(*app.thumbnails, it.photo)) {
      const auto [thumb_w, thumb_h] = app.thumbnails->sizes[it.photo];
      const float w = static_cast<float>(thumb_w), th = static_cast<float>(thumb_h);
      const float s = thumb / std::max(w, th);
      const ImVec2 min(at.x + 8 + (thumb - w * s) / 2, at.y + 2 + (thumb - th * s) / 2);
      draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), min, ImVec2(min.x + w * s, min.y + th * s));
    }
    if (open) draw->AddRect(at, ImVec2(at.x + tile_w, at.y + tile_h), IM_COL32(255, 60, 230, 255), 3.0f, 0, 2.0f);
    const float tx = at.x + thumb + 12;
    char line[64];
    std::snprintf(line, sizeof line, "%zu  %zu/30", i + 1, it.points);
    draw->AddText(ImVec2(tx, at.y + 2), IM_COL32(230, 230, 230, 255), line);
    draw->AddText(ImVec2(tx, at.y + 16), state_colour(it.state), face_state_name(it.state));
    std::string name = it.photo.stem().string();
    if (name.size() > 11) name = name.substr(0, 10) + "~";
    draw->AddText(ImVec2(tx, at.y + 30), IM_COL32(170, 170, 180, 255), name.c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s, %zu points", it.photo.filename().string().c_str(), face_state_name(it.state), it.points);
    if (open && ImGui::IsWindowAppearing()) ImGui::SetScrollHereX(0.5f);
    ImGui::PopID();
  }
  ImGui::EndChild();
  app.layout.item("queue.strip");
  if (go) app.queue_go(*go);
}

void draw_queue_side(App& app) {
  AppState& s = app.state;
  FaceQueue& q = s.queue;
  if (q.empty()) return;
  const float done = q.empty() ? 0.0f : static_cast<float>(q.finished()) / static_cast<float>(q.size());
  const int cur = q.current();
  char title[96];
  std::snprintf(title, sizeof title, "Queue: face %d of %zu", cur + 1, q.size());
  ImGui::TextUnformatted(title);
  ImGui::ProgressBar(done, ImVec2(-1, 0), q.counter_text().c_str());
  app.layout.text("queue.counter", q.counter_text());
  app.layout.value("queue.current", cur);
  app.layout.value("queue.size", static_cast<double>(q.size()));
  app.layout.value("queue.done", static_cast<double>(q.finished()));
  app.layout.value("queue.auto_placed", static_cast<double>(q.count(FaceState::auto_placed)));
  if (cur >= 0) app.layout.text("queue.state", face_state_name(q.item(static_cast<std::size_t>(cur)).state));
  ImGui::BeginDisabled(!q.previous());
  if (ImGui::Button(app.commands.label_with_shortcut("< Previous", "queue.previous").c_str())) app.commands.run("queue.previous");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(app.commands.label_with_shortcut("Next >", "queue.next").c_str())) app.commands.run("queue.next");
  app.layout.item("queue.next");
  ImGui::SameLine();
  const bool reviewed = cur >= 0 && q.item(static_cast<std::size_t>(cur)).state == FaceState::reviewed;
  if (ImGui::Button(reviewed ? "Unmark reviewed" : "Reviewed")) app.commands.run("queue.review");
  int start = static_cast<int>(s.queue_start);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##start", &start, "new face: start empty\0new face: previous face's points\0new face: Auto-place\0"))
    s.queue_start = static_cast<QueueStart>(start);
  ImGui::BeginDisabled(app.job.running());
  if (ImGui::Button("Auto-place all")) app.commands.run("queue.auto-place-all");
  app.layout.item("queue.auto-place-all");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("dlib places the 30 points on every face that has none yet");
  ImGui::SameLine();
  if (ImGui::Button("Export...")) ImGui::OpenPopup("queue.export");
  ImGui::EndDisabled();
  if (ImGui::BeginPopup("queue.export")) {
    for (const char* name : {"queue.export-pts", "queue.export-tem", "queue.export-csv", "queue.export-set"})
      if (ImGui::MenuItem(app.commands.find(name)->label.c_str())) app.commands.run(name);
    ImGui::EndPopup();
  }
  ImGui::Separator();
}

void draw_queue_menu(App& app) {
  if (!ImGui::BeginMenu("Queue")) return;
  close_menu_on_escape(app);
  for (const char* name : {"queue.open-folder", "queue.open-training-set", "", "queue.next", "queue.previous",
                           "queue.next-unfinished", "queue.review", "", "queue.auto-place-all", "queue.export-pts",
                           "queue.export-tem", "queue.export-csv", "queue.export-set", "", "job.cancel"}) {
    if (!*name) {
      ImGui::Separator();
      continue;
    }
    const Command* c = app.commands.find(name);
    if (!c) continue;
    const std::string keys = c->shortcut_text();
    if (ImGui::MenuItem(c->label.c_str(), keys.empty() ? nullptr : keys.c_str(), false, app.commands.is_enabled(name)))
      app.commands.run(name);
  }
  ImGui::EndMenu();
}

bool draw_job_bar(App& app) {
  const JobStatus st = app.job.status();
  if (st.name.empty()) return false;
  char text[200];
  if (st.fraction >= 0)
    std::snprintf(text, sizeof text, "%s: %s (%.0f%%, %.1f s)", st.name.c_str(), st.message.c_str(), st.fraction * 100.0,
                  st.seconds);
  else
    std::snprintf(text, sizeof text, "%s: %s (%.1f s)", st.name.c_str(), st.message.c_str(), st.seconds);
  // Indeterminate: a bar that sweeps, so a long decode visibly goes on.
  const float shown = st.fraction >= 0 ? static_cast<float>(st.fraction)
                                       : static_cast<float>(0.5 + 0.5 * std::sin(st.seconds * 3.0));
  ImGui::ProgressBar(shown, ImVec2(std::max(120.0f, ImGui::GetContentRegionAvail().x - 90.0f), 0), text);
  app.layout.item("job.progress");
  app.layout.text("job", st.name);
  app.layout.text("job.message", st.message);
  app.layout.value("job.fraction", st.fraction);
  ImGui::SameLine();
  ImGui::BeginDisabled(st.cancelling);
  if (ImGui::Button(st.cancelling ? "Cancelling" : "Cancel")) app.job.cancel();
  ImGui::EndDisabled();
  app.layout.item("job.cancel");
  return true;
}

}  // namespace mien::gui
