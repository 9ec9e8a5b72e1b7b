// Teach: the paper's face frame drawn on the image (base, theta, origin, the two axes)
// and, for the current sliders, each training sample's share of the normalized basis
// (ExpressionModel::contributions) as a bar chart.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "gl/overlay_renderer.h"
#include "gui/app.h"
#include "mien/face_frame.h"

namespace mien::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;

void arrow(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 colour, float thickness) {
  draw->AddLine(a, b, colour, thickness);
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::max(1.0f, std::hypot(dx, dy));
  const float ux = dx / len, uy = dy / len, head = 10.0f;
  draw->AddTriangleFilled(b, ImVec2(b.x - head * ux + head * 0.5f * uy, b.y - head * uy - head * 0.5f * ux),
                          ImVec2(b.x - head * ux - head * 0.5f * uy, b.y - head * uy + head * 0.5f * ux), colour);
}

void label(ImDrawList* draw, ImVec2 at, ImU32 colour, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + size.x + 3, at.y + size.y + 2), IM_COL32(0, 0, 0, 170), 3);
  draw->AddText(at, colour, text);
}

}  // namespace

void TeachPanel::draw_side(App& app) {
  AppState& s = app.state;
  ImGui::TextUnformatted("Teach");
  ImGui::Separator();
  ImGui::TextWrapped(
      "The face frame (paper section 2.1): base = distance between the inner eye corners (12, 14); theta = the "
      "inclination of that line; the origin lies one base below their midpoint, along the face's own vertical. "
      "Every face is rotated by -theta about its origin and divided by base, so faces of any size, position and "
      "tilt become comparable.");
  if (s.face_complete()) {
    try {
      const FaceFrame frame = FaceFrame::of(s.edit.points, *s.schema);
      ImGui::Text("base   %.2f px", frame.base);
      ImGui::Text("theta  %.2f deg", frame.theta * 180.0 / kPi);
      ImGui::Text("origin (%.1f, %.1f) px", frame.origin.x, frame.origin.y);
    } catch (const std::exception& e) {
      ImGui::TextWrapped("No face frame: %s", e.what());
    }
  } else {
    ImGui::TextWrapped("Place all points in Annotate to see the frame.");
  }
  ImGui::Checkbox("show the synthesized face", &show_synthesized);
  ImGui::Separator();
  ImGui::TextWrapped("Sliders (the same as in Mix):");
  draw_emotion_sliders(app, "teach.slider.");
  if (ImGui::Button("Neutral")) app.commands.run("mix.reset");
  ImGui::Separator();
  ImGui::TextWrapped(
      "Bars: how much each training sample's Gaussian contributes at this slider state (eq. 4, normalized so they "
      "sum to 1). The output is the weighted sum of the samples' weight rows: a sample with a long bar decides the "
      "face.");
}

void TeachPanel::draw_main(App& app, ImVec2 size) {
  AppState& s = app.state;
  if (!s.face.has_image()) {
    ImGui::TextWrapped("Open a photo first.");
    return;
  }
  const EmotionVector emotion = MixPanel::shown_emotion(app);
  const bool ok = show_synthesized && app.live.update(app.warp_renderer(), s.face, s.edit.points, s.model, emotion, s.options.stats);
  const float chart_h = std::clamp(size.y * 0.36f, 140.0f, 320.0f);
  const bool hovered = image.place("##teach", ImVec2(size.x, size.y - chart_h), s.face.image.width, s.face.image.height);
  image.view.navigate(hovered);
  app.layout.view("teach", image.view);
  try {
    app.live.ensure_source(app.warp_renderer(), s.face);
    image.compose([&](const gl::ViewTransform& t) {
      if (ok) app.warp_renderer().draw_result(t, image.view.scale < 1.0f);
      else app.warp_renderer().draw_source(t, image.view.scale < 1.0f);
      gl::OverlayScene scene;
      scene.points = ok ? app.live.synthesized() : s.edit.points;
      gl::OverlayOptions options;
      options.point_radius = 3.0f;
      app.overlay_renderer().draw(scene, options, t);
    });
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }

  // The frame of the neutral face (the one synthesis de-normalizes with).
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 vmin = image.view.viewport_min;
  const ImVec2 vmax(vmin.x + image.view.viewport_size.x, vmin.y + image.view.viewport_size.y);
  draw->PushClipRect(vmin, vmax, true);
  if (s.face_complete()) {
    try {
      const FaceFrame frame = FaceFrame::of(s.edit.points, *s.schema);
      const auto at = [&](Vec2 normalized) { return image.view.to_screen(frame.from_normalized(normalized)); };
      const Vec2 left = s.edit.points[static_cast<std::size_t>(s.schema->frame_left())];
      const Vec2 right = s.edit.points[static_cast<std::size_t>(s.schema->frame_right())];
      const ImU32 yellow = IM_COL32(255, 220, 60, 255), red = IM_COL32(255, 80, 80, 255), green = IM_COL32(80, 255, 120, 255);
      draw->AddLine(image.view.to_screen(left), image.view.to_screen(right), yellow, 3.0f);
      draw->AddCircleFilled(image.view.to_screen(left), 5, yellow);
      draw->AddCircleFilled(image.view.to_screen(right), 5, yellow);
      arrow(draw, at(Vec2(0, 0)), at(Vec2(1, 0)), red, 2.5f);
      arrow(draw, at(Vec2(0, 0)), at(Vec2(0, 1)), green, 2.5f);  // one base up: the eye-line midpoint
      draw->AddCircleFilled(at(Vec2(0, 0)), 6, IM_COL32(255, 255, 255, 255));
      char text[96];
      const ImVec2 l = image.view.to_screen(left);
      std::snprintf(text, sizeof text, "base = %.1f px", frame.base);
      label(draw, ImVec2(l.x - ImGui::CalcTextSize(text).x - 16, l.y - 22), yellow, text);
      std::snprintf(text, sizeof text, "theta = %.1f deg", frame.theta * 180.0 / kPi);
      label(draw, ImVec2(l.x - ImGui::CalcTextSize(text).x - 16, l.y - 2), yellow, text);
      const ImVec2 o = at(Vec2(0, 0));
      label(draw, ImVec2(o.x - 40, o.y + 10), IM_COL32(255, 255, 255, 255), "origin (0,0)");
      const ImVec2 xe = at(Vec2(1, 0));
      label(draw, ImVec2(xe.x + 8, xe.y - 8), red, "x: 1 base");
      const ImVec2 ym = at(Vec2(0.08, 0.55));
      label(draw, ImVec2(ym.x + 4, ym.y - 8), green, "y: 1 base, up the face");
    } catch (const std::exception& e) {
      label(draw, ImVec2(vmin.x + 10, vmin.y + 10), IM_COL32(255, 150, 120, 255), e.what());
    }
  }
  draw->PopClipRect();

  // Contributions bar chart.
  ImGui::BeginChild("contributions", ImVec2(0, chart_h - ImGui::GetStyle().ItemSpacing.y), true);
  if (!s.model.model) {
    ImGui::TextUnformatted("No model.");
  } else {
    const auto bars = s.model.model->contributions(emotion);
    ImGui::Text("Basis contributions at %s (%s, %zu centres)", format_emotion(emotion).c_str(),
                s.model.model->kind().c_str(), bars.size());
    if (bars.empty()) ImGui::TextDisabled("this model kind reports no per-sample contributions");
    float label_w = 60.0f;
    for (const auto& bar : bars) label_w = std::max(label_w, ImGui::CalcTextSize(bar.first.c_str()).x + 10.0f);
    label_w = std::min(label_w, ImGui::GetContentRegionAvail().x * 0.5f);
    const float bar_h = std::max(8.0f, std::min(18.0f, (chart_h - 50.0f) / std::max<float>(1.0f, static_cast<float>(bars.size()))));
    ImDrawList* cd = ImGui::GetWindowDrawList();
    for (const auto& [name, value] : bars) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      const float full = ImGui::GetContentRegionAvail().x - label_w - 60.0f;
      cd->PushClipRect(p, ImVec2(p.x + label_w - 6, p.y + bar_h), true);
      cd->AddText(p, IM_COL32(220, 220, 220, 255), name.c_str());
      cd->PopClipRect();
      const float w = static_cast<float>(std::clamp(value, 0.0, 1.0)) * full;
      cd->AddRectFilled(ImVec2(p.x + label_w, p.y + 1), ImVec2(p.x + label_w + full, p.y + bar_h - 1), IM_COL32(55, 55, 65, 255));
      cd->AddRectFilled(ImVec2(p.x + label_w, p.y + 1), ImVec2(p.x + label_w + w, p.y + bar_h - 1), IM_COL32(90, 170, 255, 255));
      char v[32];
      std::snprintf(v, sizeof v, "%.3f", value);
      cd->AddText(ImVec2(p.x + label_w + full + 6, p.y), IM_COL32(220, 220, 220, 255), v);
      ImGui::Dummy(ImVec2(label_w + full + 60, bar_h));
    }
  }
  ImGui::EndChild();
}

}  // namespace mien::gui
