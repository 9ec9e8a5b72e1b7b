// Annotate: guided placement of the FCPs (next point named and lit on a schematic
// face; each click places it), dragging, re-placing, arrow-key nudges, hover names,
// wheel zoom at the cursor, middle-drag / space+drag pan.
#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "gl/overlay_renderer.h"
#include "gui/app.h"
#include "gui/queue_panel.h"
#include "gui/placement_guide.h"
#include "gui/point_labels.h"

namespace mien::gui {
namespace {

constexpr float kPickRadius = 8.0f;     // screen points: how close a press must be to grab a point
constexpr float kDragThreshold = 3.0f;  // screen points: below this a press+release is a click
// Screen points: a next point whose nearest neighbour in its group is closer than this
// at fit zoom lies in a crowded region (the mouth: lip points 2-8 px apart on a 675 px
// photo); the view then zooms to that group.
constexpr double kCrowdedSpacing = 14.0;
constexpr float kAutoZoomMaxScale = 4.0f;  // screen points per image pixel: more shows only blur
constexpr double kLabelGap = 12.0;      // screen points between the cursor and a name

float distance(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

ImU32 group_colour(const std::string& group) {
  if (group == "brows") return IM_COL32(240, 190, 90, 255);
  if (group == "eyes") return IM_COL32(110, 200, 255, 255);
  return IM_COL32(255, 120, 130, 255);
}

}  // namespace

void draw_schematic_face(const App& app, int next, ImVec2 size) {
  const AppState& s = app.state;
  const ImVec2 min = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(min, ImVec2(min.x + size.x, min.y + size.y), IM_COL32(40, 40, 48, 255), 6.0f);
  if (s.schematic.size() != s.schema->size()) {
    draw->AddText(ImVec2(min.x + 8, min.y + 8), IM_COL32(200, 200, 200, 255), "(no schematic face)");
    return;
  }
  // The template spans [0,1]^2 in its longer side; leave room for the face outline.
  const float inner = std::min(size.x, size.y) * 0.62f;
  const ImVec2 centre(min.x + size.x * 0.5f, min.y + size.y * 0.47f);
  auto at = [&](Vec2 p) {
    return ImVec2(centre.x + static_cast<float>(p.x - 0.5) * inner, centre.y + static_cast<float>(p.y - 0.5) * inner);
  };
  ImVec2 outline[48];
  for (int k = 0; k < 48; ++k) {
    const float a = 2.0f * 3.14159265f * static_cast<float>(k) / 48.0f;
    outline[k] = ImVec2(centre.x + inner * 0.66f * std::cos(a), centre.y + inner * 0.06f + inner * 0.74f * std::sin(a));
  }
  draw->AddPolyline(outline, 48, IM_COL32(150, 150, 160, 200), ImDrawFlags_Closed, 1.5f);
  for (std::size_t i = 0; i < s.schematic.size(); ++i) {
    const bool placed = i < s.edit.points.size();
    const ImU32 colour = placed ? group_colour(s.schema->point(i).group) : IM_COL32(110, 110, 120, 255);
    draw->AddCircleFilled(at(s.schematic[i]), 3.0f, colour);
  }
  if (next >= 0 && next < static_cast<int>(s.schematic.size())) {
    const ImVec2 p = at(s.schematic[static_cast<std::size_t>(next)]);
    draw->AddCircleFilled(p, 6.0f, IM_COL32(255, 60, 230, 255));
    draw->AddCircle(p, 10.0f, IM_COL32(255, 60, 230, 255), 24, 2.0f);
  }
}

void AnnotatePanel::draw_side(App& app) {
  AppState& s = app.state;
  ImGui::TextUnformatted("Annotate");
  ImGui::Separator();
  draw_queue_side(app);
  if (!s.face.has_image()) {
    ImGui::TextWrapped("No photo. Open one with %s, by dropping it on the window, or on the command line: "
                       "mien FACE.jpg",
                       app.commands.label_with_shortcut("File > Open", "file.open").c_str());
    return;
  }
  ImGui::TextWrapped("%s", s.face.image_path.filename().string().c_str());
  ImGui::TextDisabled("%dx%d, saves to %s", s.face.width(), s.face.height(),
                      s.face.annotation_path.filename().string().c_str());
  app.layout.text("face.size", std::to_string(s.face.width()) + "x" + std::to_string(s.face.height()));
  if (s.face.loading()) {  // app_jobs.cpp: the preview while the full photo decodes
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("a %dx%d preview (1/%d) while the photo loads; points are placed at full size",
                       s.face.display.width, s.face.display.height, s.face.display_factor);
    ImGui::PopStyleColor();
    const JobStatus job = app.job.status();
    if (!job.name.empty())
      ImGui::ProgressBar(job.fraction < 0 ? 0.0f : static_cast<float>(job.fraction), ImVec2(-1, 0), job.message.c_str());
    app.layout.text("face.loading", "1");
    app.layout.text("face.display", std::to_string(s.face.display.width) + "x" + std::to_string(s.face.display.height));
  } else if (!s.face.display.empty()) {  // photo_preview.h
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("shown from a %dx%d copy; points, saves and exports at full size", s.face.display.width,
                       s.face.display.height);
    ImGui::PopStyleColor();
    app.layout.text("face.display", std::to_string(s.face.display.width) + "x" + std::to_string(s.face.display.height));
  }
  ImGui::ProgressBar(static_cast<float>(s.edit.points.size()) / static_cast<float>(s.schema->size()), ImVec2(-1, 0),
                     (std::to_string(s.edit.points.size()) + " / " + std::to_string(s.schema->size()) + " points").c_str());
  const int next = s.next_point();
  ImGui::Spacing();
  if (next >= 0) {
    const SchemaPoint& p = s.schema->point(static_cast<std::size_t>(next));
    ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.9f, 1.0f), "%s #%d  %s", s.annotate.replace >= 0 ? "Re-place" : "Next",
                       next, p.name.c_str());
    ImGui::TextWrapped("%s", p.where.c_str());
    app.layout.text("next_point", p.name);
  } else {
    ImGui::TextColored(ImVec4(0.4f, 1.0f, 0.5f, 1.0f), "All points placed.");
    ImGui::TextWrapped("Drag a point to move it; select it and press the arrow keys to nudge it; R re-places it.");
  }
  draw_schematic_face(app, next, ImVec2(ImGui::GetContentRegionAvail().x, 200));
  if (s.annotate.hovered >= 0) {  // the hovered point's description (its name is by the cursor)
    const SchemaPoint& h = s.schema->point(static_cast<std::size_t>(s.annotate.hovered));
    ImGui::TextWrapped("Under the cursor: #%d %s, %s", s.annotate.hovered, h.name.c_str(), h.where.c_str());
  }
  if (s.annotate.replace >= 0 && ImGui::Button("Cancel re-place")) s.annotate.replace = -1;

  if (s.annotate.selected >= 0 && s.annotate.selected < static_cast<int>(s.edit.points.size())) {
    const auto i = static_cast<std::size_t>(s.annotate.selected);
    ImGui::Separator();
    ImGui::Text("Selected #%zu %s", i, s.schema->point(i).name.c_str());
    ImGui::Text("at (%.1f, %.1f) px", s.edit.points[i].x, s.edit.points[i].y);
    if (ImGui::Button("Re-place")) app.commands.run("edit.replace-selected");
    ImGui::SameLine();
    if (ImGui::Button("Deselect")) s.annotate.selected = -1;
  }
  ImGui::Separator();
  if (ImGui::Button("Undo")) app.commands.run("edit.undo");
  ImGui::SameLine();
  if (ImGui::Button("Redo")) app.commands.run("edit.redo");
  ImGui::SameLine();
  if (ImGui::Button("Remove last")) app.commands.run("edit.remove-last-point");
  ImGui::SameLine();
  if (ImGui::Button("Auto-place")) app.commands.run("edit.auto-place");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", app.commands.label_with_shortcut("place all 30 points with dlib's face landmark model",
                                                             "edit.auto-place").c_str());
  ImGui::SameLine();
  if (ImGui::Button("Fit")) app.commands.run("view.fit");
  if (ImGui::Button(app.commands.label_with_shortcut("Save", "file.save").c_str())) app.commands.run("file.save");
  app.layout.item("annotate.save");
  ImGui::SameLine();
  if (ImGui::Button("Import .pts/.tem")) app.commands.run("file.import-points");
  ImGui::BeginDisabled(!s.face_complete());
  if (ImGui::Button("Export .pts")) app.commands.run("file.export-pts");
  ImGui::SameLine();
  if (ImGui::Button("Export .tem")) app.commands.run("file.export-tem");
  ImGui::EndDisabled();
  if (ImGui::CollapsingHeader("How to")) {
    // The shortcuts come from the commands table, so this text cannot disagree with the keys.
    auto keys = [&app](const char* name) { return app.commands.find(name)->shortcut_text(); };
    ImGui::TextWrapped(
        "Click: place the next point.  Drag a point: move it.  Right-click a point: re-place it.  "
        "Arrow keys: nudge the selected point 1 px (Shift 10 px, Ctrl 0.1 px).  %s: remove the last point.  "
        "Wheel: zoom at the cursor.  Middle drag or Space+drag: pan.  %s: fit.  %s: undo.  %s: redo.",
        keys("edit.remove-last-point").c_str(), keys("view.fit").c_str(), keys("edit.undo").c_str(),
        keys("edit.redo").c_str());
  }
  if (ImGui::CollapsingHeader("Points")) {
    for (std::size_t i = 0; i < s.schema->size(); ++i) {
      const bool placed = i < s.edit.points.size();
      const std::string label = std::to_string(i) + "  " + s.schema->point(i).name + (placed ? "" : "  (not placed)");
      if (ImGui::Selectable(label.c_str(), s.annotate.selected == static_cast<int>(i)) && placed)
        s.annotate.selected = static_cast<int>(i);
    }
  }
}

void AnnotatePanel::auto_zoom(App& app) {
  AppState& s = app.state;
  if (zoom_for_photo != s.face.image_revision) {
    zoom_for_photo = s.face.image_revision;
    zoom_for_next = -2;
    auto_zoomed = false;
    zoomed_group.clear();
  }
  const int next = s.next_point();
  if (next == zoom_for_next) return;
  zoom_for_next = next;
  if (!s.point_display.auto_zoom) return;
  const Shape predicted = predict_points(s.schematic, s.edit.points);
  const auto region = crowded_region(*s.schema, s.edit.points, predicted, next, image.view.fit_scale(), kCrowdedSpacing);
  const std::string group = next >= 0 ? s.schema->point(static_cast<std::size_t>(next)).group : std::string();
  if (region) {
    // Once per region (a group of the schema): a zoom or pan of the user's own in between stays.
    if (!auto_zoomed || group != zoomed_group) image.view.zoom_to(region->min, region->max, kAutoZoomMaxScale);
    auto_zoomed = true;
    zoomed_group = group;
  } else if (auto_zoomed) {
    image.view.fit();
    auto_zoomed = false;
    zoomed_group.clear();
  }
}

void AnnotatePanel::draw_main(App& app, ImVec2 size) {
  AppState& s = app.state;
  if (!s.face.has_image()) {
    ImGui::TextWrapped("Drop a photo here.");
    return;
  }
  draw_queue_strip(app);
  size.y -= queue_strip_height(app) > 0 ? queue_strip_height(app) + ImGui::GetStyle().ItemSpacing.y : 0.0f;
  const bool hovered = image.place("##annotate", size, s.face.width(), s.face.height());
  app.layout.view("annotate", image.view);
  const bool navigating = image.view.navigate(hovered);
  const ImGuiIO& io = ImGui::GetIO();
  Shape& points = s.edit.points;

  // Which point is under the cursor.
  int hover = -1;
  float best = kPickRadius;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float d = distance(image.view.to_screen(points[i]), io.MousePos);
    if (d <= best) {
      best = d;
      hover = static_cast<int>(i);
    }
  }
  s.annotate.hovered = hovered ? hover : -1;

  if (hovered && !navigating && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    pressed = true;
    dragging = false;
    press_point = hover;
    press_pos = io.MousePos;
    if (hover >= 0) drag_grab = points[static_cast<std::size_t>(hover)] - image.view.to_image(io.MousePos);
  }
  if (pressed && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    if (!dragging && press_point >= 0 && press_point < static_cast<int>(points.size()) &&
        distance(io.MousePos, press_pos) > kDragThreshold) {
      dragging = true;
      app.record("move point " + std::to_string(press_point));
      s.annotate.selected = press_point;
    }
    if (dragging) {
      Vec2 p = image.view.to_image(io.MousePos) + drag_grab;
      p = glm::clamp(p, Vec2(0, 0), Vec2(s.face.width(), s.face.height()));
      points[static_cast<std::size_t>(press_point)] = p;
      app.points_changed();
    }
  }
  if (pressed && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    pressed = false;
    if (!dragging) {
      const Vec2 p = image.view.to_image(press_pos);
      const int next = s.next_point();
      if (next >= 0 && image.view.contains_image_point(p)) {
        if (s.annotate.replace >= 0) {
          app.record("re-place point " + std::to_string(next));
          points[static_cast<std::size_t>(next)] = p;
          s.annotate.replace = -1;
          s.annotate.selected = next;
        } else {
          app.record("place point " + std::to_string(next));
          points.push_back(p);
          s.annotate.selected = -1;
        }
        app.points_changed();
      } else {
        s.annotate.selected = press_point;
      }
    }
    dragging = false;
  }
  if (hovered && hover >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    s.annotate.selected = hover;
    s.annotate.replace = hover;
  }
  // After this frame's clicks, so the layout report and the drawing show the zoom the
  // next click will be aimed with.
  auto_zoom(app);
  app.layout.view("annotate", image.view);
  app.layout.value("annotate.auto_zoomed", auto_zoomed ? 1 : 0);
  if (std::any_of(app.key_events().begin(), app.key_events().end(),
                  [](const App::KeyEvent& k) { return k.key == GLFW_KEY_ESCAPE; })) {
    s.annotate.replace = -1;
    s.annotate.selected = -1;
  }

  // Arrow keys nudge the selected point (each press one undo step).
  const int sel = s.annotate.selected;
  if (sel >= 0 && sel < static_cast<int>(points.size()) && !io.WantTextInput) {
    const double step = 1.0;  // image pixels; Shift 10, Ctrl 0.1 (below)
    Vec2 delta(0, 0);
    for (const App::KeyEvent& k : app.key_events()) {
      const double d = (k.mods & GLFW_MOD_SHIFT) ? 10.0 : ((k.mods & GLFW_MOD_CONTROL) ? 0.1 : step);
      if (k.key == GLFW_KEY_LEFT) delta.x -= d;
      if (k.key == GLFW_KEY_RIGHT) delta.x += d;
      if (k.key == GLFW_KEY_UP) delta.y -= d;
      if (k.key == GLFW_KEY_DOWN) delta.y += d;
    }
    if (delta != Vec2(0, 0)) {
      app.record("nudge point " + std::to_string(sel));
      points[static_cast<std::size_t>(sel)] += delta;
      app.points_changed();
    }
  }

  try {
    {
      PhaseTimer timer(app.phases.upload_ms);
      app.live.ensure_source(app.warp_renderer(), s.face);
    }
    image.compose([&](const gl::ViewTransform& t) {
      if (app.live.can_draw_source(s.face))  // not while the photo's first texture goes up
        app.warp_renderer().draw_source(app.live.texture_view(t), image.view.scale * static_cast<float>(app.live.display_factor()) < 1.0f);
      gl::OverlayScene scene;
      scene.points = points;
      scene.selected = s.annotate.selected;
      scene.next = s.annotate.replace;
      gl::OverlayOptions options;
      options.point_radius = 4.0f;
      app.overlay_renderer().draw(scene, options, t);
    });
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw_point_labels(draw, image.view, *s.schema, points, {s.point_display.numbers, s.point_display.contours});

  // The hovered point's name, or the next point's, by the cursor: on the side of it with
  // the fewest points (placement_guide.h), so the name hides neither the spot being
  // clicked nor the neighbours (a tooltip below-right covered half the mouth).
  std::string name;
  ImU32 colour = IM_COL32(255, 120, 240, 255);
  if (s.annotate.hovered >= 0) {
    name = "#" + std::to_string(s.annotate.hovered) + " " + s.schema->point(static_cast<std::size_t>(s.annotate.hovered)).name;
    colour = IM_COL32(255, 255, 255, 255);
  } else if (hovered && !navigating && s.next_point() >= 0) {
    name = s.schema->point(static_cast<std::size_t>(s.next_point())).name;
  }
  if (!name.empty()) {
    std::vector<Vec2> near;
    for (const Vec2& p : points) {
      const ImVec2 q = image.view.to_screen(p);
      if (std::abs(q.x - io.MousePos.x) < 300 && std::abs(q.y - io.MousePos.y) < 100) near.push_back(Vec2(q.x, q.y));
    }
    const ImVec2 text = ImGui::CalcTextSize(name.c_str());
    const Vec2 at = label_position(Vec2(io.MousePos.x, io.MousePos.y), Vec2(text.x + 4, text.y + 2), near, kLabelGap);
    const ImVec2 a(static_cast<float>(at.x), static_cast<float>(at.y));
    draw->AddRectFilled(a, ImVec2(a.x + text.x + 4, a.y + text.y + 2), IM_COL32(0, 0, 0, 170), 3.0f);
    draw->AddText(ImVec2(a.x + 2, a.y + 1), colour, name.c_str());
    app.layout.rect("annotate.label", a, ImVec2(text.x + 4, text.y + 2));
  }
}

}  // namespace mien::gui
