#pragma once
// The Teach view: the paper's method as six numbered steps a teacher steps through
// (Points, Frame, Network, RBN1 vs RBN2 vs additive, Displacements, Warp), each drawn
// live for the face, model and sliders given, with one paragraph that describes the
// model actually loaded. The same page is drawn in the app's Teach view, exported
// from it as a PNG, and rendered headless by `mien teach --step N` (teach_offscreen.h):
// the page needs a current GL 3.3 context and an ImGui frame, not the App.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "gui/image_panel.h"
#include "mien/image.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien::gl {
class WarpRenderer;
class OverlayRenderer;
struct OverlayScene;
struct OverlayOptions;
}  // namespace mien::gl

namespace mien::gui {

class LayoutReport;
class WarmMemory;

inline constexpr int kTeachSteps = 6;

/// "Points", "Frame", "Network", "RBN1 vs RBN2 vs additive", "Displacements", "Warp".
const char* teach_step_title(int step);

/// What the page shows; nothing here is owned.
struct TeachInputs {
  const Image* photo = nullptr;        ///< the neutral photo (its size and pixels are the page's pixels)
  /// What the photo panels show and warp: null for `photo` itself, or its reduced display
  /// copy (photo_preview.h) with `texture_factor` photo pixels per texel, for a photo
  /// too large to upload (an 8000x8000 photo would be a 256 MB texture).
  const Image* texture = nullptr;
  int texture_factor = 1;
  int photo_revision = 0;              ///< changes when the photo's pixels change
  const Shape* neutral = nullptr;      ///< its 30 FCPs, pixels
  const ExpressionModel* model = nullptr;
  std::string model_label;             ///< file name, for the page header
  EmotionVector emotion{};             ///< the sliders
  const Schema* schema = &Schema::fcp30();
  double time = -1.0;                  ///< seconds, for animations; < 0 = show their end state
};

/// The teacher's choices: copyable, so an export renders exactly what is on screen.
struct TeachSettings {
  int step = 1;                 ///< 1 .. kTeachSteps
  bool presenter = false;       ///< larger text for a projector
  int slice_a = 0;              ///< step 3: the slider of the 1D slice and the heat map's x
  int slice_b = 4;              ///< step 3: the heat map's y slider (surprised)
  double sigma = 0.0;           ///< step 3: the width tried (0 = the model's own)
  double animation_start = 0.0; ///< step 2: when its animation (re)started, TeachInputs::time units
  int picked_triangle = -1;     ///< step 6: -1 = the triangle that moves most
  double arrow_gain = 3.0;      ///< step 5: arrows drawn this many times longer in frame coordinates
};

class TeachView {
 public:
  TeachSettings settings;

  TeachView();
  ~TeachView();
  TeachView(const TeachView&) = delete;
  TeachView& operator=(const TeachView&) = delete;

  /// The whole page at the cursor: header (step n/6, title), the step's paragraph and
  /// its figure, `size` points. Needs a current GL context (for the photo panels).
  /// Labels are logged (teach_charts.h) and, when `layout` is given, reported.
  void draw_page(const TeachInputs& in, ImVec2 size, LayoutReport* layout);
  /// Step-specific controls for the side panel (sigma, slice sliders, picked triangle).
  void draw_controls(const TeachInputs& in);

  /// The paragraph of `step` for the loaded model (plain text, one paragraph).
  static std::string paragraph(int step, const TeachInputs& in);

  /// True while step 2's animation plays at `time` (the window must keep redrawing).
  bool animating(double time) const;

  /// The app's window: a texture over LiveWarp::kWholeUploadPixels goes up in steps over
  /// several frames (warm memory, bands, the target: live_warp.h) and the photo panels
  /// are empty until it is in. Off (one upload in the frame) for the offscreen page.
  bool upload_in_steps = false;
  /// True while a texture is going up in steps (the window must keep drawing frames).
  bool uploading() const { return uploading_; }

  /// Mouse-picked triangle of step 6, or the automatic choice when none was picked.
  int shown_triangle() const { return shown_triangle_; }

 private:
  // One step's figure inside [min, min + size).
  void draw_points(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_frame(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_network(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_network_rbf(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_network_additive(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_compare(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_displacements(const TeachInputs& in, ImVec2 min, ImVec2 size);
  void draw_warp(const TeachInputs& in, ImVec2 min, ImVec2 size);

  /// The rig of the input face (cached while the face is unchanged).
  const FaceRig& rig(const TeachInputs& in);
  /// The rig in the texture's pixels (the input rig when there is no display copy), for
  /// the mouth layer, which is drawn in the texture's pixels.
  const FaceRig& texture_rig(const TeachInputs& in);
  /// Uploads the texture when it changed; false while it is still going up in steps.
  bool ensure_texture(const TeachInputs& in);
  /// Draws the photo (warped to `moved`, or neutral when null) into panel `id` at
  /// [min, min + size) with an overlay; returns the panel (its view maps pixels to screen).
  /// `focus_face` frames the face (its points' box, grown) instead of the whole photo.
  ImagePanel& photo(const std::string& id, const TeachInputs& in, ImVec2 min, ImVec2 size,
                    const std::vector<Vec2>* moved, const gl::OverlayScene* scene,
                    const gl::OverlayOptions* options, bool focus_face = false);
  /// The bundled model of `kind` ("rbn1", "rbn2", "additive"), loaded once; null on failure.
  const ExpressionModel* bundled(const std::string& kind);

  std::unique_ptr<gl::WarpRenderer> warp_;
  std::unique_ptr<gl::OverlayRenderer> overlay_;
  int uploaded_revision_ = -1;
  const Image* uploaded_photo_ = nullptr;
  bool uploading_ = false;
  int last_step_frame_ = -1;  ///< ImGui's frame count at the last upload step
  std::unique_ptr<WarmMemory> warm_;
  Shape texture_rig_neutral_;
  int texture_rig_w_ = 0, texture_rig_h_ = 0;
  FaceRig texture_rig_;
  std::map<std::string, ImagePanel> panels_;
  /// Each photo panel's last overlay layer and what it was made from (photo()).
  struct LayerCache {
    const Image* photo = nullptr;
    int revision = -1;
    Shape neutral;
    std::vector<Vec2> to;
    bool with_layer = false;
    ImageLayer layer;
    unsigned generation = 0;  ///< counts the layers made for this panel
  };
  std::map<std::string, LayerCache> layers_;
  /// What the warp renderer's target holds: the panel and the inputs of its last render.
  /// A panel asking for the same again draws it as it is: on a large photo's 2000x2000
  /// display copy a render is a 16 MB blit on the UI thread and 4 megapixels for
  /// llvmpipe, which step 6 (two panels) paid twice a frame for an unchanged picture.
  struct Rendered {
    std::string id;
    const Image* photo = nullptr;
    int revision = -1;
    std::vector<Vec2> from, to;
    unsigned layer_generation = 0;
  };
  Rendered rendered_;
  Shape rig_neutral_;
  int rig_w_ = 0, rig_h_ = 0;
  FaceRig rig_;
  std::map<std::string, std::unique_ptr<ExpressionModel>> bundled_;
  std::map<std::string, std::string> bundled_errors_;
  int shown_triangle_ = -1;
  /// Step 3 drew one chart instead of its grid: the window is too small (teach_step_network.cpp).
  bool figure_compact_ = false;
  std::string error_;
};

}  // namespace mien::gui
