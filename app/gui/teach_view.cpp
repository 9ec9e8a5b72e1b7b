// The Teach page: header, one paragraph, the step's figure; the shared helpers the
// steps draw with (the face rig, photo panels through the GL warp, bundled models).
#include "gui/teach_view.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "gl/overlay_renderer.h"
#include "gl/warp_renderer.h"
#include "gui/layout_report.h"
#include "gui/teach_charts.h"
#include "gui/live_warp.h"
#include "gui/teach_fonts.h"
#include "gui/warm_memory.h"
#include "mien/paths.h"
#include "mien/synthesis.h"

namespace mien::gui {

const char* teach_step_title(int step) {
  static const char* titles[] = {"Points", "Frame", "Network", "RBN1 vs RBN2 vs additive", "Displacements", "Warp"};
  return step >= 1 && step <= kTeachSteps ? titles[step - 1] : "?";
}

namespace {

/// Teach explains the paper's method, so it warps with the paper's triangles whatever
/// mode Mix is in (its step 6 draws that mesh and its pixel walk).
SynthesisOptions teach_options() {
  SynthesisOptions o;
  o.warp = kPaperWarpMode;
  return o;
}

}  // namespace

TeachView::TeachView() = default;
TeachView::~TeachView() = default;

const FaceRig& TeachView::rig(const TeachInputs& in) {
  if (rig_neutral_ != *in.neutral || rig_w_ != in.photo->width || rig_h_ != in.photo->height || rig_.mesh.vertices.empty()) {
    rig_ = build_face_rig(*in.neutral, in.photo->width, in.photo->height, teach_options());
    rig_neutral_ = *in.neutral;
    rig_w_ = in.photo->width;
    rig_h_ = in.photo->height;
  }
  return rig_;
}

const FaceRig& TeachView::texture_rig(const TeachInputs& in) {
  if (!in.texture) return rig(in);
  const double f = static_cast<double>(in.texture_factor);
  if (texture_rig_neutral_ != *in.neutral || texture_rig_w_ != in.texture->width || texture_rig_h_ != in.texture->height ||
      texture_rig_.mesh.vertices.empty()) {
    Shape scaled = *in.neutral;
    for (Vec2& p : scaled) p /= f;
    texture_rig_ = build_face_rig(scaled, in.texture->width, in.texture->height, teach_options());  // as LiveWarp does for Mix
    texture_rig_neutral_ = *in.neutral;
    texture_rig_w_ = in.texture->width;
    texture_rig_h_ = in.texture->height;
  }
  return texture_rig_;
}

bool TeachView::ensure_texture(const TeachInputs& in) {
  const Image& tex = in.texture ? *in.texture : *in.photo;
  if (!uploading_ && uploaded_revision_ == in.photo_revision && uploaded_photo_ == &tex) return true;
  if (!upload_in_steps || tex.width * tex.height <= LiveWarp::kWholeUploadPixels) {
    warp_->set_source(tex);
  } else {
    // One step a frame, however many panels the step draws.
    if (uploading_ && last_step_frame_ == ImGui::GetFrameCount()) return false;
    last_step_frame_ = ImGui::GetFrameCount();
    // As LiveWarp::ensure_source: warm the two textures' memory, then bands of rows,
    // then the target, each a frame's step (llvmpipe: 50 ms to allocate a 2000x2000
    // texture from cold memory, 100-240 ms to upload one whole).
    if (!uploading_ || uploaded_photo_ != &tex || uploaded_revision_ != in.photo_revision || !warp_->source_pending()) {
      if (!warm_) warm_ = std::make_unique<WarmMemory>();
      uploading_ = true;
      uploaded_photo_ = &tex;
      uploaded_revision_ = in.photo_revision;
      if (!warm_->warm(WarmMemory::texture_bytes(tex.width, tex.height), 2, LiveWarp::kWarmBudgetMs)) return false;
      warm_->release();
      warp_->begin_source(tex);
    }
    if (!warp_->continue_source(tex, LiveWarp::kUploadBudgetMs)) return false;
  }
  uploading_ = false;
  uploaded_revision_ = in.photo_revision;
  uploaded_photo_ = &tex;
  rendered_ = {};  // a new source: the target's last render is gone
  for (auto& [name, panel] : panels_) panel.view.fit_pending = true;  // a new photo: fit it
  return true;
}

ImagePanel& TeachView::photo(const std::string& id, const TeachInputs& in, ImVec2 min, ImVec2 size,
                             const std::vector<Vec2>* moved, const gl::OverlayScene* scene,
                             const gl::OverlayOptions* options, bool focus_face) {
  if (!warp_) warp_ = std::make_unique<gl::WarpRenderer>();
  if (!overlay_) overlay_ = std::make_unique<gl::OverlayRenderer>();
  const bool ready = ensure_texture(in);
  const FaceRig& r = rig(in);
  // The page works in the photo's pixels; the renderer in the texture's (a display copy
  // of a very large photo: its vertices divided by the copy's factor).
  const double f = in.texture ? static_cast<double>(in.texture_factor) : 1.0;
  if (ready) {
    std::vector<Vec2> from = r.mesh.vertices, to = moved ? *moved : r.mesh.vertices;
    if (f != 1.0) {
      for (Vec2& p : from) p /= f;
      for (Vec2& p : to) p /= f;
    }
    // The mouth interior as in Mix: an opened mouth shows a cavity and teeth, not lip
    // skin stretched across the gap. The teach rig is the paper's triangle mesh, whose
    // first vertices are the FCPs, so the synthesized points can be read off `moved`.
    // The layer is made on the CPU (the expression texture reads the photo's skin around
    // the face): 10+ ms on a large photo's display copy, so each panel keeps its last one
    // while the photo, the face and the moved points are the same.
    const Image& tex = in.texture ? *in.texture : *in.photo;
    LayerCache& cache = layers_[id];
    if (cache.photo != &tex || cache.revision != in.photo_revision || cache.neutral != *in.neutral || cache.to != to ||
        cache.with_layer != (moved != nullptr)) {
      cache.layer = ImageLayer{};
      const FaceRig& tr = texture_rig(in);
      if (moved && r.mesh.landmark_count == r.neutral.size() && moved->size() >= r.neutral.size() &&
          tr.mesh.vertices.size() == to.size()) {
        SynthesizedFace face;
        face.points.assign(to.begin(), to.begin() + static_cast<std::ptrdiff_t>(r.neutral.size()));
        face.moved = to;
        cache.layer = overlay_layer(tex, tr, face);
      }
      cache.photo = &tex;
      cache.revision = in.photo_revision;
      cache.neutral = *in.neutral;
      cache.to = to;
      cache.with_layer = moved != nullptr;
      ++cache.generation;
    }
    // A panel without moved points shows the photo itself (draw_source below: the
    // identity warp's pixels, without the render). A warped one renders only when what
    // it shows differs from the target's last render (Rendered, teach_view.h).
    const bool same = rendered_.id == id && rendered_.photo == &tex && rendered_.revision == in.photo_revision &&
                      rendered_.from == from && rendered_.to == to && rendered_.layer_generation == cache.generation;
    if (moved && !same) {
      warp_->set_mesh(from, r.mesh.triangles);
      warp_->set_destination(to);
      warp_->set_layer(cache.layer);
      warp_->render();
      rendered_ = {id, &tex, in.photo_revision, std::move(from), std::move(to), cache.generation};
    }
  }
  ImagePanel& panel = panels_[id];
  ImGui::SetCursorScreenPos(min);
  panel.place(("##teach." + id).c_str(), size, in.photo->width, in.photo->height);
  if (focus_face) {
    Vec2 lo = (*in.neutral)[0], hi = lo;
    for (const Vec2& p : *in.neutral) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const Vec2 c = (lo + hi) * 0.5;
    const double half = std::max(hi.x - lo.x, hi.y - lo.y) * 0.5 * 1.45;
    ImageView& v = panel.view;
    v.scale = static_cast<float>(std::min(v.viewport_size.x, v.viewport_size.y) / (2 * half));
    v.offset = ImVec2(static_cast<float>(v.viewport_size.x / 2 - c.x * v.scale),
                      static_cast<float>(v.viewport_size.y / 2 - c.y * v.scale));
    v.fit_pending = false;
  }
  panel.compose([&](const gl::ViewTransform& t) {
    // Until the texture is in (a few frames), the panel shows the overlay alone.
    if (ready) {
      gl::ViewTransform texels = t;
      texels.zoom *= f;
      const bool smooth = panel.view.scale * static_cast<float>(f) < 1.0f;
      if (moved) warp_->draw_result(texels, smooth);
      else warp_->draw_source(texels, smooth);
    }
    if (scene && options) overlay_->draw(*scene, *options, t);
  });
  return panel;
}

const ExpressionModel* TeachView::bundled(const std::string& kind) {
  auto it = bundled_.find(kind);
  if (it != bundled_.end()) return it->second.get();
  if (bundled_errors_.count(kind)) return nullptr;
  try {
    auto model = load_model(asset_path("models/" + kind + ".json"));
    return (bundled_[kind] = std::move(model)).get();
  } catch (const std::exception& e) {
    bundled_errors_[kind] = e.what();
    return nullptr;
  }
}

void TeachView::draw_page(const TeachInputs& in, ImVec2 size, LayoutReport* layout) {
  teach::label_log().clear();
  settings.step = std::clamp(settings.step, 1, kTeachSteps);
  ImFont* font = teach_font(settings.presenter);
  if (font) ImGui::PushFont(font);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);

  // Header: where we are in the walk-through, and what is loaded.
  const float pad = 10.0f;
  const float line_h = ImGui::GetTextLineHeightWithSpacing();
  float y = origin.y + pad;
  {
    const std::string title = teach::format("Step %d of %d   %s", settings.step, kTeachSteps, teach_step_title(settings.step));
    ImGui::SetWindowFontScale(1.35f);
    const ImVec2 ts = ImGui::CalcTextSize(title.c_str());
    teach::label(draw, ImVec2(origin.x + pad, y), ImVec2(ts.x + 2, ts.y), title, IM_COL32(255, 255, 255, 255));
    ImGui::SetWindowFontScale(1.0f);
    std::string right = in.model ? teach::format("model: %s (%s)   sliders: %s", in.model_label.c_str(),
                                                 in.model->kind().c_str(), format_emotion(in.emotion).c_str())
                                 : std::string("no model loaded");
    const ImVec2 rs = ImGui::CalcTextSize(right.c_str());
    // Six dots: the steps, the current one lit.
    const float dot_step = 16.0f, dots_x = origin.x + pad + ts.x + 24;
    for (int k = 1; k <= kTeachSteps; ++k) {
      const ImVec2 c(dots_x + static_cast<float>(k - 1) * dot_step, y + ts.y / 2);
      draw->AddCircleFilled(c, k == settings.step ? 5.5f : 4.0f,
                            k == settings.step ? IM_COL32(255, 210, 80, 255) : IM_COL32(120, 120, 130, 255));
    }
    // The model and sliders at the right end of the title line, or on a line of their own
    // under it when they would run into the dots (presenter mode's large text, a narrow page).
    const float dots_end = dots_x + static_cast<float>(kTeachSteps - 1) * dot_step + 16.0f;
    const float right_x = origin.x + size.x - pad - rs.x - 2;
    if (right_x >= dots_end) {
      teach::label(draw, ImVec2(right_x, y + (ts.y - rs.y) / 2), ImVec2(rs.x + 2, rs.y), right, IM_COL32(170, 200, 255, 255));
      y += ts.y + 6;
    } else {
      y += ts.y + 4;
      teach::label(draw, ImVec2(origin.x + pad, y), ImVec2(rs.x + 2, rs.y), right, IM_COL32(170, 200, 255, 255));
      y += rs.y + 6;
    }
  }
  // The paragraph: wrapped to the page width. On a short page (a 640x400 window) it
  // would take the whole height and leave the figure none: there it gets at most a quarter
  // of what is left, in a box that scrolls (the mouse wheel), and the figure the rest.
  const std::string text = paragraph(settings.step, in);
  const float wrap_w = size.x - 2 * pad;
  const float text_h = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap_w).y;
  const float text_line = ImGui::GetTextLineHeight();  // a wrapped paragraph's line pitch: the box shows whole lines
  const float max_text_h = text_line * std::max(3.0f, std::floor((origin.y + size.y - y) / 4 / text_line));
  ImGui::SetCursorScreenPos(ImVec2(origin.x + pad, y));
  if (text_h <= max_text_h) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap_w);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
  } else {
    ImGui::BeginChild("##teach.paragraph", ImVec2(wrap_w, max_text_h), false);
    ImGui::PushTextWrapPos(0.0f);  // the box's width, less its scroll bar
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    if (layout) layout->item("teach.paragraph");
  }
  y = ImGui::GetItemRectMax().y + line_h * 0.4f;
  draw->AddLine(ImVec2(origin.x + pad, y), ImVec2(origin.x + size.x - pad, y), IM_COL32(255, 255, 255, 40));
  y += 6;

  const ImVec2 fig_min(origin.x + pad, y);
  const ImVec2 fig_size(size.x - 2 * pad, origin.y + size.y - y - pad);
  if (layout) {
    layout->rect("teach.page", origin, size);
    layout->rect("teach.figure", fig_min, fig_size);
    // What the photo panels draw (the photo, or its display copy) and whether it is in.
    const Image* tex = in.texture ? in.texture : in.photo;
    if (tex) layout->text("teach.texture", std::to_string(tex->width) + "x" + std::to_string(tex->height));
    layout->value("teach.uploading", uploading_ ? 1 : 0);
  }
  error_.clear();
  if (!in.photo || in.photo->empty() || !in.neutral || in.neutral->size() != in.schema->size()) {
    teach::tag(draw, fig_min, "Open a photo and place all 30 points (Annotate) to see this step.", IM_COL32(255, 200, 120, 255));
  } else if (!in.model && settings.step != 1 && settings.step != 2) {
    teach::tag(draw, fig_min, "Load or train a model to see this step.", IM_COL32(255, 200, 120, 255));
  } else {
    try {
      switch (settings.step) {
        case 1: draw_points(in, fig_min, fig_size); break;
        case 2: draw_frame(in, fig_min, fig_size); break;
        case 3: draw_network(in, fig_min, fig_size); break;
        case 4: draw_compare(in, fig_min, fig_size); break;
        case 5: draw_displacements(in, fig_min, fig_size); break;
        case 6: draw_warp(in, fig_min, fig_size); break;
      }
    } catch (const std::exception& e) {
      error_ = e.what();
      teach::tag(draw, fig_min, std::string("Cannot draw this step: ") + e.what(), IM_COL32(255, 140, 120, 255));
    }
  }
  draw->PopClipRect();
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + size.y));
  ImGui::Dummy(ImVec2(size.x, 0));
  if (font) ImGui::PopFont();
  if (layout) {
    for (const teach::LabelRecord& l : teach::label_log()) layout->label(l.text, l.text_size, l.box_min, l.box_size);
    layout->value("teach.step", settings.step);
    layout->value("teach.compact", settings.step == 3 && figure_compact_ ? 1 : 0);
    layout->value("teach.triangle", shown_triangle_);
    layout->value("teach.picked", settings.picked_triangle >= 0 ? 1 : 0);
    layout->value("teach.labels", static_cast<double>(teach::label_log().size()));
  }
}

}  // namespace mien::gui
