// Step 4, RBN1 vs RBN2 vs additive: one mixture and one weak degree through the three
// bundled models on this face, each with its output arrows and a number that says how
// far its answer is from what it should be:
//   mixture row: the output against the sum of the model's own single-emotion parts
//                (what a blend of the two expressions moves), relative;
//   degree row:  the output against the measured/authored degree sample, which RBN1
//                reproduces exactly (it was trained on it), relative.
#include <algorithm>
#include <cmath>

#include "gl/overlay_renderer.h"
#include "gui/teach_charts.h"
#include "gui/teach_view.h"

namespace mien::gui {
namespace {

double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

double relative_gap(const std::vector<double>& got, const std::vector<double>& want) {
  std::vector<double> d(got.size());
  for (std::size_t i = 0; i < got.size(); ++i) d[i] = got[i] - want[i];
  return norm(d) / std::max(1e-12, norm(want));
}

std::vector<double> plus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> s(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) s[i] = a[i] + b[i];
  return s;
}

}  // namespace

void TeachView::draw_compare(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float line_h = ImGui::GetTextLineHeight();

  // The two inputs: the sliders when they mix two emotions, else the paper's happy +
  // surprised at (1, 1); the sliders' single emotion when it is a weak degree, else
  // happy at 0.6 (the weakest degree RBN1 was trained on).
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (in.emotion[i] != 0.0) active.push_back(i);
  EmotionVector mixture{};
  if (active.size() >= 2) mixture = in.emotion;
  else mixture[0] = 1.0, mixture[4] = 1.0;
  EmotionVector degree{};
  if (active.size() == 1 && in.emotion[active[0]] < 1.0) degree = in.emotion;
  else degree[active.size() == 1 ? active[0] : 0] = 0.6;
  std::size_t degree_emotion = 0;
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (degree[i] != 0.0) degree_emotion = i;
  // The two largest parts of the mixture (the metric compares against their sum).
  std::vector<std::size_t> parts;
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (mixture[i] != 0.0) parts.push_back(i);

  const char* kinds[3] = {"rbn1", "rbn2", "additive"};
  const ExpressionModel* models[3] = {bundled("rbn1"), bundled("rbn2"), bundled("additive")};
  const ExpressionModel* reference_degrees = models[0];  // RBN1 reproduces its degree samples

  float head_w = ImGui::CalcTextSize("mixture").x;
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    head_w = std::max(head_w, ImGui::CalcTextSize((std::string(kEmotionNames[i]) + " 0.00").c_str()).x);
  head_w += 12;
  const float col_w = (size.x - head_w) / 3;
  const float caption_h = 2 * line_h + 10;
  const float top_h = line_h + 8;
  const float row_h = (size.y - top_h) / 2;
  for (int c = 0; c < 3; ++c) {
    const float fc = static_cast<float>(c);
    const std::string t = std::string(kinds[c]) + (c == 0 ? "  (degrees)" : c == 1 ? "  (mixtures)" : "  (both)");
    teach::label(draw, ImVec2(min.x + head_w + fc * col_w, min.y), ImVec2(col_w, top_h), t, IM_COL32(255, 255, 255, 255), 0.5f);
  }
  for (int row = 0; row < 2; ++row) {
    const EmotionVector& e = row == 0 ? mixture : degree;
    const float y0 = min.y + top_h + static_cast<float>(row) * row_h;
    // Row heading: what went in.
    std::string what = row == 0 ? "mixture" : "degree";
    teach::label(draw, ImVec2(min.x, y0 + 4), ImVec2(head_w - 6, line_h + 2), what, IM_COL32(255, 220, 120, 255));
    int line = 1;
    for (std::size_t i = 0; i < kEmotionCount; ++i)
      if (e[i] != 0.0) {
        const std::string t = teach::format("%s %.2g", std::string(kEmotionNames[i]).c_str(), e[i]);
        teach::label(draw, ImVec2(min.x, y0 + 4 + static_cast<float>(line++) * (line_h + 2)), ImVec2(head_w - 6, line_h + 2), t,
                     IM_COL32(220, 220, 225, 255));
      }
    for (int c = 0; c < 3; ++c) {
      const ImVec2 cell(min.x + head_w + static_cast<float>(c) * col_w + 4, y0 + 2);
      const ImVec2 cell_size(col_w - 8, row_h - caption_h - 6);
      if (!models[c]) {
        teach::tag(draw, cell, std::string("bundled ") + kinds[c] + " missing", IM_COL32(255, 140, 120, 255));
        continue;
      }
      const FaceRig& r = rig(in);
      const SynthesizedFace face = synthesize_face(r, *models[c], e);
      gl::OverlayScene scene;
      gl::OverlayOptions options;
      scene.points = face.points;
      scene.arrow_from = *in.neutral;
      scene.arrow_to = face.points;
      options.show_arrows = true;
      options.point_radius = 2.0f;
      options.line_width = 2.0f;
      photo(std::string("compare.") + kinds[c] + (row == 0 ? ".mix" : ".degree"), in, cell, cell_size, &face.moved,
            &scene, &options, true);
      // The number under the face.
      const std::vector<double> out = models[c]->displacement_vector(e);
      std::string verdict;
      ImU32 colour = IM_COL32(150, 230, 150, 255);
      if (row == 0 && parts.size() >= 2) {
        std::vector<double> sum(out.size(), 0.0);
        for (std::size_t k : parts) {
          EmotionVector one{};
          one[k] = mixture[k];
          sum = plus(sum, models[c]->displacement_vector(one));
        }
        const double gap = relative_gap(out, sum);
        verdict = teach::format("%.0f%% off the sum of its parts", 100 * gap);
        if (gap > 0.5) colour = IM_COL32(255, 120, 100, 255);
        else if (gap > 0.2) colour = IM_COL32(255, 210, 110, 255);
      } else if (row == 1 && reference_degrees) {
        const double gap = relative_gap(out, reference_degrees->displacement_vector(e));
        verdict = teach::format("%.0f%% off the trained %s %.2g", 100 * gap,
                                std::string(kEmotionNames[degree_emotion]).c_str(), degree[degree_emotion]);
        if (gap > 0.3) colour = IM_COL32(255, 120, 100, 255);
        else if (gap > 0.1) colour = IM_COL32(255, 210, 110, 255);
      }
      const std::string moved = teach::format("largest move %.1f px", face.largest_move_px);
      const float ty = cell.y + cell_size.y + 4;
      teach::label(draw, ImVec2(cell.x, ty), ImVec2(cell_size.x, line_h + 2), verdict, colour, 0.5f);
      teach::label(draw, ImVec2(cell.x, ty + line_h + 4), ImVec2(cell_size.x, line_h + 2), moved,
                   IM_COL32(190, 190, 200, 255), 0.5f);
    }
  }
}

}  // namespace mien::gui
