// Mix: six emotion sliders (paper order) drive the model, the FCPs and the GPU warp
// every frame; neutral and synthesized side by side or toggled; Figure 2 presets;
// overlays; an animation from neutral to the sliders; PNG / PNG-sequence export.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "mien/emotion.h"
#include "mien/model_reach.h"
#include "gl/overlay_renderer.h"
#include "gui/app.h"
#include "gui/documents.h"
#include "gui/neutral_caption.h"
#include "gui/point_labels.h"
#include "gui/presets.h"

namespace mien::gui {

EmotionVector MixPanel::shown_emotion(const App& app) {
  EmotionVector e = app.state.edit.mix;
  if (app.state.mix.playing)
    for (double& v : e) v *= app.state.mix.play_t;
  return e;
}

void MixPanel::draw_side(App& app) {
  AppState& s = app.state;
  ImGui::TextUnformatted("Mix");
  ImGui::Separator();
  ImGui::Text("Model: %s", s.model.model ? s.model.label.c_str() : "(none)");
  if (s.model.model) ImGui::TextDisabled("kind %s", s.model.model->kind().c_str());
  if (ImGui::Button("Load model...")) app.commands.run("model.load");
  ImGui::SameLine();
  if (ImGui::Button("Use bundled")) app.commands.run("model.use-bundled");
  if (s.mix_face().has_image()) {
    ImGui::TextDisabled("face: %s", s.mix_face().image_path.filename().string().c_str());
    if (&s.mix_face() == &s.subject_neutral)  // an expressive photo is open in Annotate
      ImGui::TextWrapped("(the subject's neutral photo: %s is expressive, so it is not warped)",
                         s.face.image_path.filename().string().c_str());
  }
  ImGui::Spacing();
  draw_emotion_sliders(app, "mix.slider.");
  if (ImGui::Button("Neutral")) app.commands.run("mix.reset");
  app.layout.item("mix.reset");
  ImGui::SameLine();
  if (ImGui::Button(s.mix.playing ? "Playing..." : app.commands.label_with_shortcut("Play", "mix.play").c_str()))
    app.commands.run("mix.play");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  float seconds = static_cast<float>(s.mix.play_seconds);
  if (ImGui::SliderFloat("s", &seconds, 0.3f, 5.0f, "%.1f s")) s.mix.play_seconds = seconds;

  if (ImGui::CollapsingHeader("Presets (paper Figure 2)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushID("presets");  // preset buttons are named like the sliders
    int column = 0;
    for (const Preset& p : figure2_presets()) {
      if (p.id == "happy-1.0" || p.id == "happy+sad") column = 0;
      if (column > 0) ImGui::SameLine();
      if (ImGui::SmallButton(p.id.c_str())) app.commands.run("mix.preset." + p.id);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.label.c_str());
      column = (column + 1) % 3;
    }
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    int layout = static_cast<int>(s.mix.layout);
    ImGui::RadioButton("side by side", &layout, 0);
    ImGui::SameLine();
    ImGui::RadioButton("synthesized", &layout, 1);
    ImGui::SameLine();
    ImGui::RadioButton("neutral", &layout, 2);
    s.mix.layout = static_cast<MixLayout>(layout);
    ImGui::Checkbox("points", &s.mix.show_points);
    ImGui::SameLine();
    ImGui::Checkbox("mesh", &s.mix.show_mesh);
    ImGui::SameLine();
    ImGui::Checkbox("arrows", &s.mix.show_arrows);
    ImGui::SameLine();
    ImGui::Checkbox("fold-overs", &s.mix.show_foldovers);
    // The paper's piecewise-affine warp or the smooth field without creases.
    int warp = s.mix.warp == WarpMode::smooth ? 1 : 0;
    ImGui::TextUnformatted("warp");
    ImGui::SameLine();
    ImGui::RadioButton("triangles", &warp, 0);
    app.layout.item("mix.warp.triangles");
    ImGui::SameLine();
    ImGui::RadioButton("smooth", &warp, 1);
    app.layout.item("mix.warp.smooth");
    s.mix.warp = warp == 1 ? WarpMode::smooth : WarpMode::triangles;
    app.layout.text("mix.warp", std::string(warp_mode_name(s.mix.warp)));
    // The folds and wrinkles an expression makes in the skin, drawn over the warp.
    ImGui::Checkbox("wrinkles", &s.mix.expression_texture);
    app.layout.item("mix.texture");
  }
  if (ImGui::CollapsingHeader("Export", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Button("Frame as PNG...")) app.commands.run("mix.export-frame");
    ImGui::SetNextItemWidth(120);
    ImGui::SliderInt("frames", &s.mix.export_frames, 2, 120);
    ImGui::SameLine();
    if (ImGui::Button("Animation...")) app.commands.run("mix.export-animation");
    if (app.ffmpeg_available) ImGui::TextDisabled("PNG sequence + animation.gif + animation.mp4 (ffmpeg)");
    else ImGui::TextWrapped("PNG sequence only: ffmpeg is not on PATH, so no GIF or video "
                            "(Debian: apt install ffmpeg).");
  }
  ImGui::Separator();
  // Below everything, so that a model's note never moves the buttons above (the inert
  // sliders' own names are greyed where they are).
  draw_inert_emotions_note(app);
  if (!app.live.problem().empty()) ImGui::TextWrapped("Cannot synthesize: %s", app.live.problem().c_str());
  else if (!app.live.foldovers().empty())
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%zu fold-over triangle(s) (shown red)", app.live.foldovers().size());
  else ImGui::TextDisabled("no fold-overs");
}

void MixPanel::draw_main(App& app, ImVec2 size) {
  AppState& s = app.state;
  const FaceDocument& face = s.mix_face();
  const Shape& points = s.mix_points();
  if (!face.has_image()) {
    ImGui::TextWrapped("Open a photo with File > Open or drop one here.");
    return;
  }
  const EmotionVector emotion = shown_emotion(app);
  app.live.set_warp_mode(s.mix.warp);
  app.live.set_expression_texture(s.mix.expression_texture);
  const bool ok = app.live.update(app.warp_renderer(), face, points, s.model, emotion, s.options.stats);
  const int w = face.width(), h = face.height();
  app.layout.text("mix.face", face.image_path.filename().string());
  if (ok) {  // the synthesized FCPs, "x,y x,y ...", for the GUI tests to compare with the CLI's
    std::string text;
    char xy[64];
    for (const Vec2& p : app.live.synthesized()) {
      std::snprintf(xy, sizeof xy, "%s%.6f,%.6f", text.empty() ? "" : " ", p.x, p.y);
      text += xy;
    }
    app.layout.text("mix.synthesized", text);
  }
  const float label_h = ImGui::GetTextLineHeightWithSpacing();
  const bool both = s.mix.layout == MixLayout::side_by_side;
  const bool show_neutral = both || s.mix.layout == MixLayout::neutral;
  const bool show_synth = both || s.mix.layout == MixLayout::synthesized;
  const float panel_w = both ? (size.x - ImGui::GetStyle().ItemSpacing.x) * 0.5f : size.x;
  const ImVec2 panel_size(panel_w, size.y - label_h);

  gl::OverlayOptions options;
  options.show_points = s.mix.show_points;
  options.show_edges = s.mix.show_mesh;
  options.show_arrows = s.mix.show_arrows;
  options.show_highlighted = s.mix.show_foldovers;

  const PointLabelOptions labels{s.point_display.numbers, s.point_display.contours};
  bool neutral_hovered = false, synth_hovered = false;
  if (show_neutral) {
    ImGui::BeginGroup();
    const FaceDocument& photo = s.mix_face();
    const bool known_neutral = &photo == &s.subject_neutral || is_bundled(photo.image_path);
    const NeutralCaption caption = neutral_caption(photo.image_path, known_neutral);
    if (caption.warning) ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", caption.text.c_str());
    else ImGui::TextUnformatted(caption.text.c_str());
    app.layout.text("mix.neutral_caption", caption.text);
    neutral_hovered = neutral.place("##neutral", panel_size, w, h);
    neutral.view.navigate(neutral_hovered);
    app.layout.view("neutral", neutral.view);
    try {
      {
        PhaseTimer timer(app.phases.upload_ms);
        app.live.ensure_source(app.warp_renderer(), face);
      }
      neutral.compose([&](const gl::ViewTransform& t) {
        if (app.live.can_draw_source(face))  // not while the photo's first texture goes up
          app.warp_renderer().draw_source(app.live.texture_view(t), neutral.view.scale < 1.0f);
        gl::OverlayScene scene;
        scene.points = points;
        gl::OverlayOptions o = options;
        o.show_edges = s.mix.show_mesh && ok;
        if (o.show_edges) {
          scene.mesh_vertices = app.live.mesh().vertices;
          scene.triangles = app.live.mesh().triangles;
        }
        o.show_arrows = false;
        app.overlay_renderer().draw(scene, o, t);
      });
      draw_point_labels(ImGui::GetWindowDrawList(), neutral.view, *s.schema, points, labels);
    } catch (const std::exception& e) {
      s.messages.error(e.what());
    }
    ImGui::EndGroup();
    if (both) ImGui::SameLine();
  }
  if (show_synth) {
    ImGui::BeginGroup();
    ImGui::Text("synthesized: %s", format_emotion(emotion).c_str());
    synth_hovered = synthesized.place("##synthesized", panel_size, w, h);
    synthesized.view.navigate(synth_hovered);
    app.layout.view("synthesized", synthesized.view);
    try {
      synthesized.compose([&](const gl::ViewTransform& t) {
        if (!ok) {
          if (app.live.can_draw_source(face))
            app.warp_renderer().draw_source(app.live.texture_view(t), synthesized.view.scale < 1.0f);
          return;
        }
        app.warp_renderer().draw_result(app.live.texture_view(t), synthesized.view.scale < 1.0f);
        gl::OverlayScene scene;
        scene.points = app.live.synthesized();
        scene.mesh_vertices = app.live.moved();
        scene.triangles = app.live.mesh().triangles;
        scene.highlighted_triangles = app.live.foldovers();
        scene.arrow_from = points;
        scene.arrow_to = app.live.synthesized();
        app.overlay_renderer().draw(scene, options, t);
      });
      if (ok) draw_point_labels(ImGui::GetWindowDrawList(), synthesized.view, *s.schema, app.live.synthesized(), labels);
    } catch (const std::exception& e) {
      s.messages.error(e.what());
    }
    if (!ok) {
      const ImVec2 at(synthesized.view.viewport_min.x + 12, synthesized.view.viewport_min.y + 12);
      ImGui::GetWindowDrawList()->AddText(at, IM_COL32(255, 180, 120, 255), app.live.problem().c_str());
    }
    ImGui::EndGroup();
  }
  // Side by side, one zoom and pan serve both images: the one being navigated leads.
  if (both) {
    if (neutral_hovered) {
      synthesized.view.scale = neutral.view.scale;
      synthesized.view.offset = neutral.view.offset;
    } else {
      neutral.view.scale = synthesized.view.scale;
      neutral.view.offset = synthesized.view.offset;
    }
  }
}


void draw_inert_emotions_note(App& app) {
  const auto& model = app.state.model.model;
  if (!model) return;
  // Six evaluations of the model: cheap enough for every frame, and never stale.
  const std::vector<std::size_t> inert = inert_emotions(*model);
  if (inert.empty()) return;
  std::string names;
  for (std::size_t e : inert) names += (names.empty() ? "" : ", ") + std::string(kEmotionNames[e]);
  const std::string note = "This model moves (almost) nothing for " + names +
                           ": it was not trained on " + (inert.size() == 1 ? "it." : "them.");
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.75f, 0.3f, 1.0f));
  ImGui::TextWrapped("%s", note.c_str());
  ImGui::PopStyleColor();
  app.layout.text("mix.inert", names);
}

void draw_emotion_sliders(App& app, const std::string& layout_prefix) {
  auto& s = app.state;
  // Emotions the model was not trained on are greyed where they are (the note saying why
  // is at the foot of the panel, where it moves nothing).
  const std::vector<std::size_t> inert = s.model.model ? inert_emotions(*s.model.model) : std::vector<std::size_t>{};
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    const std::string name(kEmotionNames[i]);
    const bool untrained = std::find(inert.begin(), inert.end(), i) != inert.end();
    if (untrained) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    // Dragged and typed (Ctrl+click) values alike stay in the one range every front end offers.
    const double lo = kEmotionRange.min, hi = kEmotionRange.max;
    const double before = s.edit.mix[i];
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80);
    ImGui::SliderScalar(name.c_str(), ImGuiDataType_Double, &s.edit.mix[i], &lo, &hi, "%.2f",
                        ImGuiSliderFlags_AlwaysClamp);
    if (untrained) ImGui::PopStyleColor();
    // A typed value outside the range is clamped when entered: say so while typing,
    // so that a 2 that comes back as 1 is no surprise.
    if (ImGui::IsItemActive() && ImGui::GetIO().WantTextInput)
      ImGui::SetTooltip("%s: %.2f to %.2f; a value outside is set to the nearest end", name.c_str(), lo, hi);
    else if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Drag, or Ctrl+click to type a value (%.2f to %.2f)", lo, hi);
    s.edit.mix = clamp_emotion(s.edit.mix);
    undo_guard(app, "slider " + name, [&](Editable& e) { e.mix[i] = before; });
    app.layout.item(layout_prefix + name);
  }
}

}  // namespace mien::gui
