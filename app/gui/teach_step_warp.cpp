// Step 6, Warp: the mesh on the neutral and on the synthesized face; one triangle (the
// one that moves most, or the one clicked) highlighted in both, its affine map written
// out, the pixels it carries counted; fold-overs drawn in red and explained.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <tuple>

#include "gl/overlay_renderer.h"
#include "gui/teach_charts.h"
#include "gui/teach_view.h"

namespace mien::gui {
namespace {

bool inside(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const double d1 = signed_area(p, a, b), d2 = signed_area(p, b, c), d3 = signed_area(p, c, a);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

int triangle_at(const std::vector<Triangle>& tris, const std::vector<Vec2>& v, Vec2 p) {
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (inside(p, v[static_cast<std::size_t>(tris[t][0])], v[static_cast<std::size_t>(tris[t][1])], v[static_cast<std::size_t>(tris[t][2])]))
      return static_cast<int>(t);
  return -1;
}

/// Pixel centres inside the triangle (what the warper writes for it), as `inside`
/// counts them, a row at a time: the row's span from where its centre line crosses the
/// edges, its two ends then settled by `inside` itself (rounding at an edge). Testing
/// every pixel of the box instead cost step 6 8-12 ms a frame on a large photo, whose
/// moving triangle covers 10^5 pixels (perf, at load 5-7).
long pixel_count(Vec2 a, Vec2 b, Vec2 c) {
  const int x0 = static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))), x1 = static_cast<int>(std::ceil(std::max({a.x, b.x, c.x})));
  const int y0 = static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))), y1 = static_cast<int>(std::ceil(std::max({a.y, b.y, c.y})));
  const auto in = [&](int x, double yc) { return inside(Vec2(x + 0.5, yc), a, b, c); };
  long n = 0;
  for (int y = y0; y <= y1; ++y) {
    const double yc = y + 0.5;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      if ((p.y - yc) * (q.y - yc) > 0) continue;  // the edge is above or below the row
      if (p.y == q.y) {
        lo = std::min({lo, p.x, q.x});
        hi = std::max({hi, p.x, q.x});
      } else {
        const double x = p.x + (yc - p.y) * (q.x - p.x) / (q.y - p.y);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (lo > hi) continue;
    int l = std::clamp(static_cast<int>(std::ceil(lo - 0.5)), x0, x1 + 1);
    int r = std::clamp(static_cast<int>(std::floor(hi - 0.5)), x0 - 1, x1);
    while (l <= r && !in(l, yc)) ++l;
    while (l - 1 >= x0 && in(l - 1, yc)) --l;
    while (r >= l && !in(r, yc)) --r;
    while (r + 1 <= x1 && in(r + 1, yc)) ++r;
    if (r >= l) n += r - l + 1;
  }
  return n;
}

}  // namespace

void TeachView::draw_warp(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float line_h = ImGui::GetTextLineHeight();
  const FaceRig& r = rig(in);
  const SynthesizedFace face = synthesize_face(r, *in.model, in.emotion);
  const auto& tris = r.mesh.triangles;
  const auto& from = r.mesh.vertices;
  const auto& to = face.moved;

  int shown = settings.picked_triangle;
  if (shown < 0 || shown >= static_cast<int>(tris.size())) {
    // The triangle that moves most, among those not thinner than a third of the typical
    // area (a sliver between the lips moves a lot but shows nothing).
    std::vector<double> areas;
    for (const Triangle& t : tris)
      areas.push_back(std::abs(signed_area(from[static_cast<std::size_t>(t[0])], from[static_cast<std::size_t>(t[1])], from[static_cast<std::size_t>(t[2])])));
    std::vector<double> sorted = areas;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 4), sorted.end());
    const double small = sorted[sorted.size() / 4];
    double best = -1;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      double moved = 0;
      for (int k : tris[t]) moved += glm::length(to[static_cast<std::size_t>(k)] - from[static_cast<std::size_t>(k)]);
      if (areas[t] >= small && moved > best) best = moved, shown = static_cast<int>(t);
    }
  }
  shown_triangle_ = shown;

  const float text_h = 5 * (line_h + 4) + 8;
  const ImVec2 img_size((size.x - 12) / 2, size.y - text_h);
  gl::OverlayScene scene;
  gl::OverlayOptions options;
  options.show_points = false;
  options.show_edges = true;
  options.show_highlighted = true;
  options.edge_colour = {1.0f, 1.0f, 1.0f, 0.35f};
  scene.triangles = tris;
  scene.highlighted_triangles = face.foldovers;
  scene.mesh_vertices = from;
  ImagePanel& left = photo("warp.source", in, min, img_size, nullptr, &scene, &options, true);
  scene.mesh_vertices = to;
  const ImVec2 rmin(min.x + img_size.x + 12, min.y);
  ImagePanel& right = photo("warp.destination", in, rmin, img_size, &face.moved, &scene, &options, true);

  // Picking: a click on either image picks the triangle under the cursor there.
  for (auto* pv : {&left, &right}) {
    if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left)) break;
    const ImVec2 m = ImGui::GetMousePos();
    const ImageView& v = pv->view;
    if (m.x < v.viewport_min.x || m.y < v.viewport_min.y || m.x > v.viewport_min.x + v.viewport_size.x ||
        m.y > v.viewport_min.y + v.viewport_size.y)
      continue;
    const int t = triangle_at(tris, pv == &left ? from : to, v.to_image(m));
    if (t >= 0) settings.picked_triangle = shown = shown_triangle_ = t;
  }

  const Triangle& tri = tris[static_cast<std::size_t>(shown)];
  const Vec2 s0 = from[static_cast<std::size_t>(tri[0])], s1 = from[static_cast<std::size_t>(tri[1])], s2 = from[static_cast<std::size_t>(tri[2])];
  const Vec2 d0 = to[static_cast<std::size_t>(tri[0])], d1 = to[static_cast<std::size_t>(tri[1])], d2 = to[static_cast<std::size_t>(tri[2])];
  const ImU32 fill = IM_COL32(255, 200, 40, 110), edge = IM_COL32(255, 220, 60, 255);
  for (auto [pv, a, b, c] : {std::tuple{&left, s0, s1, s2}, std::tuple{&right, d0, d1, d2}}) {
    const ImageView& v = pv->view;
    draw->PushClipRect(v.viewport_min, ImVec2(v.viewport_min.x + v.viewport_size.x, v.viewport_min.y + v.viewport_size.y), true);
    draw->AddTriangleFilled(v.to_screen(a), v.to_screen(b), v.to_screen(c), fill);
    draw->AddTriangle(v.to_screen(a), v.to_screen(b), v.to_screen(c), edge, 2.0f);
    draw->PopClipRect();
  }
  teach::tag(draw, ImVec2(min.x + 4, min.y + 4), "neutral: source triangle", edge);
  teach::tag(draw, ImVec2(rmin.x + 4, rmin.y + 4), "synthesized: destination triangle", edge);

  // The affine map source -> destination: [x' y']^T = M [x y]^T + t, from the three corners.
  const Vec2 e1 = s1 - s0, e2 = s2 - s0, f1 = d1 - d0, f2 = d2 - d0;
  const double det = e1.x * e2.y - e2.x * e1.y;
  double a = 1, b = 0, c = 0, d = 1;
  if (std::abs(det) > 1e-12) {
    a = (f1.x * e2.y - f2.x * e1.y) / det;
    b = (f2.x * e1.x - f1.x * e2.x) / det;
    c = (f1.y * e2.y - f2.y * e1.y) / det;
    d = (f2.y * e1.x - f1.y * e2.x) / det;
  }
  const double tx = d0.x - (a * s0.x + b * s0.y), ty = d0.y - (c * s0.x + d * s0.y);
  const long src_px = pixel_count(s0, s1, s2), dst_px = pixel_count(d0, d1, d2);
  const auto vertex_name = [&](int k) {
    if (k < static_cast<int>(r.mesh.landmark_count)) return std::to_string(k);
    const std::size_t derived = static_cast<std::size_t>(k) - r.mesh.landmark_count;  // derived points come next
    return derived < r.mesh.derived_count && derived < r.derived.size() ? r.derived[derived].name : std::string("anchor");
  };
  float y = min.y + img_size.y + 8;
  const ImU32 text = IM_COL32(230, 230, 235, 255);
  const auto line = [&](const std::string& t, ImU32 colour) {
    teach::label(draw, ImVec2(min.x, y), ImVec2(size.x, line_h + 2), t, colour);
    y += line_h + 4;
  };
  line(teach::format("triangle %d of %zu, corners %s, %s, %s%s", shown, tris.size(), vertex_name(tri[0]).c_str(),
                     vertex_name(tri[1]).c_str(), vertex_name(tri[2]).c_str(),
                     settings.picked_triangle < 0 ? " (moves most; click another)" : " (picked)"),
       edge);
  line(teach::format("x' = %.4f x %+.4f y %+.2f      y' = %.4f x %+.4f y %+.2f   (pixels)", a, b, tx, c, d, ty), text);
  line(teach::format("area scale det = %.3f; it carries %ld source pixels onto %ld destination pixels", a * d - b * c,
                     src_px, dst_px),
       text);
  line("The warper runs the map backwards: each destination pixel centre inside the triangle samples the photo at "
       "its source point (bilinear).",
       IM_COL32(190, 190, 200, 255));
  if (face.foldovers.empty())
    line(teach::format("No fold-overs at these sliders: all %zu triangles keep their orientation.", tris.size()),
         IM_COL32(150, 230, 150, 255));
  else
    line(teach::format("%zu fold-over(s) in red: their corners crossed, so the triangle is drawn mirrored over its "
                       "neighbours. Lower the sliders or move the points apart.", face.foldovers.size()),
         IM_COL32(255, 120, 100, 255));
}

void TeachView::draw_controls(const TeachInputs& in) {
  TeachSettings& t = settings;
  switch (t.step) {
    case 2:
      if (ImGui::Button("Replay the normalization")) t.animation_start = in.time;
      break;
    case 3: {
      if (!in.model || (in.model->kind() != "rbn1" && in.model->kind() != "rbn2")) {
        ImGui::TextWrapped("The network figure of an RBF model (rbn1, rbn2) has a sigma to try here.");
        break;
      }
      const char* names[kEmotionCount];
      for (std::size_t i = 0; i < kEmotionCount; ++i) names[i] = kEmotionNames[i].data();
      ImGui::TextUnformatted("Slice along, and heat map x:");
      ImGui::SetNextItemWidth(-1);
      ImGui::Combo("##slice_a", &t.slice_a, names, static_cast<int>(kEmotionCount));
      ImGui::TextUnformatted("Heat map y:");
      ImGui::SetNextItemWidth(-1);
      ImGui::Combo("##slice_b", &t.slice_b, names, static_cast<int>(kEmotionCount));
      ImGui::TextUnformatted("Sigma to try (0 = the model's own):");
      float sigma = static_cast<float>(t.sigma);
      ImGui::SetNextItemWidth(-1);
      ImGui::SliderFloat("##sigma", &sigma, 0.0f, 3.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
      t.sigma = sigma;
      break;
    }
    case 5: {
      float gain = static_cast<float>(t.arrow_gain);
      ImGui::TextUnformatted("Arrows in the frame drawn longer by:");
      ImGui::SetNextItemWidth(-1);
      ImGui::SliderFloat("##gain", &gain, 1.0f, 10.0f, "x%.0f");
      t.arrow_gain = gain;
      break;
    }
    case 6:
      ImGui::TextWrapped("Click a triangle on either face to inspect it.");
      if (ImGui::Button("Back to the triangle that moves most")) t.picked_triangle = -1;
      break;
    default:
      break;
  }
}

}  // namespace mien::gui
