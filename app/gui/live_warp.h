#pragma once
// The per-frame pipeline of the Mix and Teach views: sliders -> model -> synthesized
// FCPs (pixels) -> mesh vertices -> GPU warp. Work is skipped when nothing it depends
// on changed, so an idle window costs nothing and a slider drag costs one model
// evaluation and one warp per frame. In update(), problems (incomplete face, degenerate
// frame, coincident points, GL errors) become a message (problem()), never an exception.

#include <string>
#include <vector>

#include "gl/warp_renderer.h"
#include "gui/app_state.h"
#include "gui/warm_memory.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"

namespace mien::gui {

class LiveWarp {
 public:
  /// Updates the renderer for `emotion`. True when a warp result matching the inputs
  /// is ready (then synthesized()/mesh()/moved() describe it). `finish` waits for the
  /// GPU so warp_ms() measures the whole warp (--stats).
  bool update(gl::WarpRenderer& renderer, const FaceDocument& face, const Shape& neutral,
              const ModelSlot& model, const EmotionVector& emotion, bool finish);

  /// Uploads the face's photo when it changed since the last call (gl::GlUnavailable or
  /// gl::GlFailure on failure: the only call here that throws). Above kWholeUploadPixels
  /// it goes up in steps over several calls: first the memory its textures will take is
  /// faulted in (warm_memory.h, kWarmBudgetMs a frame; while a large photo's preview is
  /// shown this is done for the display copy to come), then bands of rows, about
  /// kUploadBudgetMs a frame, then the target texture, each step in a frame of its own.
  void ensure_source(gl::WarpRenderer& renderer, const FaceDocument& face);
  bool has_source(const FaceDocument& face) const { return face.has_image() && image_revision_ == face.image_revision; }
  /// The renderer's texture may be drawn for `face`: its own, or its preview's while
  /// the photo's texture is still going up (display_factor() and texture_view() then
  /// describe the preview, so the photo is drawn in the same place).
  bool can_draw_source(const FaceDocument& face) const;

  /// True from the first step of an upload in steps to its last: the window keeps drawing
  /// frames meanwhile instead of waiting for events (App::busy).
  bool uploading() const { return uploading_; }

  /// Sources up to this many pixels are uploaded in one call (a 675x675 London photo).
  static constexpr int kWholeUploadPixels = 700 * 700;
  static constexpr double kUploadBudgetMs = 12.0;
  static constexpr double kWarmBudgetMs = 5.0;

  /// The warp mode of the next update; a change rebuilds the rig (and the GL mesh).
  void set_warp_mode(WarpMode mode) {
    if (mode != options_.warp) mesh_valid_ = false;
    options_.warp = mode;
  }
  WarpMode warp_mode() const { return options_.warp; }
  /// Whether the expression texture is drawn; a change rebuilds the rig.
  void set_expression_texture(bool on) {
    if (on != options_.expression_texture) mesh_valid_ = false;
    options_.expression_texture = on;
  }

  /// Forces a rebuild on the next update (e.g. a new GL renderer).
  void invalidate() {
    valid_ = false;
    image_revision_ = -1;
    staging_revision_ = -1;
    source_path_.clear();
    uploading_ = false;
  }

  /// In the photo's pixels (also when a large photo is warped in its display copy).
  const Shape& synthesized() const { return synthesized_; }
  const FaceRig& rig() const { return rig_; }  ///< in the renderer's pixels (display_factor())
  const Mesh& mesh() const { return mesh_; }   ///< in the photo's pixels
  const std::vector<Vec2>& moved() const { return moved_; }
  /// Photo pixels per renderer pixel: 1, or the display copy's factor (photo_preview.h).
  int display_factor() const { return factor_; }
  /// `t` (image pixels -> view) for drawing the renderer's textures, which hold the display copy.
  gl::ViewTransform texture_view(gl::ViewTransform t) const {
    t.zoom *= factor_;
    return t;
  }
  const std::vector<int>& foldovers() const { return face_.foldovers; }
  const SynthesizedFace& face() const { return face_; }  ///< in the renderer's pixels
  const std::string& problem() const { return problem_; }
  double warp_ms() const { return warp_ms_; }
  bool warped_this_frame() const { return warped_this_frame_; }

 private:
  void adopt(const FaceDocument& face, int factor);
  WarmMemory warm_;
  bool uploading_ = false;
  int image_revision_ = -1;
  int staging_revision_ = -1;            ///< the revision whose texture is going up in bands
  std::filesystem::path source_path_;    ///< the photo the renderer's texture shows
  int factor_ = 1;
  Mesh mesh_;
  Shape synthesized_;
  std::vector<Vec2> moved_;
  Shape mesh_neutral_;
  int model_revision_ = -1;
  EmotionVector emotion_{};
  bool valid_ = false;
  bool mesh_valid_ = false;
  SynthesisOptions options_;
  FaceRig rig_;
  SynthesizedFace face_;
  std::string problem_;
  double warp_ms_ = 0.0;
  bool warped_this_frame_ = false;
};

}  // namespace mien::gui
