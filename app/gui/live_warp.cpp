#include "gui/live_warp.h"

#include <chrono>

#include "gui/photo_preview.h"
#include "mien/error.h"
#include "mien/point_checks.h"

namespace mien::gui {

void LiveWarp::ensure_source(gl::WarpRenderer& renderer, const FaceDocument& face) {
  if (image_revision_ == face.image_revision && face.loading()) {
    // The preview is up and the photo decodes: warm the memory of its display copy's
    // textures now, so they are allocated without page faults when it lands.
    const PixelSize d = reduced_size(face.loading_width, face.loading_height);
    if (d.width * d.height > kWholeUploadPixels) warm_.warm(WarmMemory::texture_bytes(d.width, d.height), 2, kWarmBudgetMs);
    return;
  }
  if (image_revision_ == face.image_revision || !face.has_image()) return;
  const Image& shown = face.shown();
  const int factor = face.display.empty() ? 1 : face.display_factor;
  if (shown.width * shown.height <= kWholeUploadPixels) {
    staging_revision_ = -1;
    image_revision_ = -1;
    renderer.set_source(shown);
    adopt(face, factor);
    return;
  }
  // A big texture goes up in bands across frames (llvmpipe takes 100-240 ms for a
  // megapixel or four): the frame stays short, and until the last band the renderer
  // keeps the previous texture, which is still drawn when it is this photo's preview.
  if (staging_revision_ != face.image_revision || !renderer.source_pending()) {
    // Two textures (the source and the warp's target) of this size, warm first.
    uploading_ = true;
    if (!warm_.warm(WarmMemory::texture_bytes(shown.width, shown.height), 2, kWarmBudgetMs)) return;
    warm_.release();  // the driver's two allocations below take these pages
    renderer.begin_source(shown);
    staging_revision_ = face.image_revision;
  }
  if (renderer.continue_source(shown, kUploadBudgetMs)) {
    staging_revision_ = -1;
    adopt(face, factor);
  }
}

void LiveWarp::adopt(const FaceDocument& face, int factor) {
  uploading_ = false;
  mesh_valid_ = false;
  valid_ = false;
  image_revision_ = face.image_revision;
  source_path_ = face.image_path;
  factor_ = factor;
}

bool LiveWarp::can_draw_source(const FaceDocument& face) const {
  // The texture of this photo, or of its preview while the photo's texture goes up.
  return face.has_image() && image_revision_ >= 0 && (image_revision_ == face.image_revision || source_path_ == face.image_path);
}

bool LiveWarp::update(gl::WarpRenderer& renderer, const FaceDocument& face, const Shape& neutral,
                      const ModelSlot& model, const EmotionVector& emotion, bool finish) {
  warped_this_frame_ = false;
  if (!face.has_image()) {
    problem_ = "no photo open";
    return false;
  }
  const bool complete = face.has_image() && neutral.size() == Schema::fcp30().size();
  if (!complete) {
    problem_ = "the face has " + std::to_string(neutral.size()) + " of " +
               std::to_string(Schema::fcp30().size()) + " points: finish it in Annotate";
    valid_ = false;
    return false;
  }
  if (!model.model) {
    problem_ = "no model: train one in Train or load one (File > Open)";
    valid_ = false;
    return false;
  }
  try {
    ensure_source(renderer, face);
  } catch (const std::exception& e) {
    problem_ = e.what();
    return false;
  }
  if (!can_draw_source(face)) {
    problem_ = "loading the photo";
    valid_ = false;
    return false;
  }
  const bool new_mesh = !mesh_valid_ || neutral != mesh_neutral_;
  const bool new_output = new_mesh || !valid_ || model.revision != model_revision_ || emotion != emotion_;
  if (!new_output) return true;

  const auto t0 = std::chrono::steady_clock::now();
  try {
    // A very large photo is warped in its display copy (the points divided by the copy's
    // factor); what the overlays and the panels read is scaled back to the photo's pixels.
    const double f = static_cast<double>(factor_);
    const Image& shown = face.shown();
    if (new_mesh) {
      mesh_valid_ = false;
      check_distinct_points(neutral, face.annotation_path.filename().string());
      Shape scaled = neutral;
      for (Vec2& p : scaled) p /= f;
      rig_ = build_face_rig(scaled, shown.width, shown.height, options_);
      renderer.set_mesh(rig_.mesh.vertices, rig_.mesh.triangles);
      mesh_ = rig_.mesh;
      for (Vec2& v : mesh_.vertices) v *= f;
      mesh_neutral_ = neutral;
      mesh_valid_ = true;
    }
    face_ = synthesize_face(rig_, *model.model, emotion);
    renderer.set_destination(face_.moved);
    renderer.set_layer(overlay_layer(shown, rig_, face_));
    synthesized_ = face_.points;
    moved_ = face_.moved;
    for (Vec2& p : synthesized_) p *= f;
    for (Vec2& p : moved_) p *= f;
    renderer.render();
    if (finish) renderer.finish();
  } catch (const std::exception& e) {
    problem_ = e.what();
    valid_ = false;
    return false;
  }
  model_revision_ = model.revision;
  emotion_ = emotion;
  valid_ = true;
  problem_.clear();
  warped_this_frame_ = true;
  warp_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

}  // namespace mien::gui
