#include "mien/expression_texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "mien/assert.h"
#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/schema.h"

namespace mien {

namespace {

// FCP30 indices (docs/fcp30.md). ".L" is the image-left half of the face.
constexpr int kBrowLOuter = 0, kBrowLInner = 4, kBrowRInner = 5, kBrowROuter = 9;
constexpr int kEyeLOuter = 10, kEyeLTop = 11, kEyeLInner = 12, kEyeLBottom = 13;
constexpr int kEyeRInner = 14, kEyeRTop = 15, kEyeROuter = 16, kEyeRBottom = 17;
constexpr int kMouthL = 18, kLipUpperL = 19, kLipUpperMid = 20, kLipUpperR = 21, kMouthR = 22;
constexpr int kLipLowerR = 23, kLipLowerMid = 24, kLipLowerL = 25, kLipInnerLower = 29;

/// 0 below `from`, 1 above `to`, linear between: continuous and non-decreasing.
double ramp(double v, double from, double to) { return std::clamp((v - from) / (to - from), 0.0, 1.0); }

/// One fold: a soft line along a polyline in the synthesized face's normalized frame
/// (base units, y up). Its ratio offset at distance d from the line is
/// depth * exp(-(d / half_width)^2), the depth interpolated between the vertices (a
/// fold fades out where its end vertices have depth 0). Negative depth: a shadow.
struct Crease {
  std::vector<Vec2> points;
  std::vector<double> depth;
  double half_width = 0.03;
};

void add(std::vector<Crease>& out, std::vector<Vec2> points, std::vector<double> depth, double scale,
         double half_width) {
  MIEN_ASSERT(points.size() == depth.size() && points.size() >= 2, "a crease has 2 or more vertices, one depth each");
  if (scale == 0) return;
  for (double& d : depth) d *= scale;
  out.push_back({std::move(points), std::move(depth), half_width});
}

/// The folds of `f` on a face whose synthesized FCPs in their own normalized frame are
/// `s`. Places are from the London faces' mean neutral layout (inner eye corners at
/// x = -0.5, 0.5 on the eye line y = 1; brows 0.35-0.75 above it; mouth corners at
/// (-0.69, -0.82), (0.70, -0.81); the nose's wings at about (+-0.44, -0.1)) and move
/// with the synthesized points they hang from.
std::vector<Crease> fold_creases(const FoldDepths& f, const Shape& s) {
  std::vector<Crease> c;
  const double sides[2] = {-1.0, 1.0};  // image-left (L) is -x, so "outward" there is -x

  // Glabellar frown lines (AU4): two near-vertical furrows between the inner brows,
  // closer together the more the brows are drawn in, converging a little downward;
  // a fainter, shorter pair outside them; the skin between them bunches (highlight).
  if (f.frown > 0) {
    const Vec2 bl = s[kBrowLInner], br = s[kBrowRInner];
    const double gap = std::max(0.1, br.x - bl.x);
    const double mx = 0.5 * (bl.x + br.x);
    const double top = std::max(bl.y, br.y) + 0.08, bottom = std::min(bl.y, br.y) - 0.26;
    for (double side : sides) {
      const double x0 = mx + side * (0.27 * gap + 0.03), x1 = mx + side * (0.27 * gap - 0.01);
      add(c, {{x0, top}, {x0 + side * 0.01, top - 0.12}, {x1 + side * 0.01, bottom + 0.10}, {x1, bottom}},
          {0.0, 1.0, 0.9, 0.0}, -0.36 * f.frown, 0.045);
      const double x2 = mx + side * (0.27 * gap + 0.11);
      add(c, {{x2, top - 0.04}, {x2 + side * 0.01, top - 0.14}, {x2 - side * 0.01, bottom + 0.14}},
          {0.0, 1.0, 0.0}, -0.20 * f.frown, 0.04);
    }
    add(c, {{mx, top - 0.02}, {mx, 0.5 * (top + bottom)}, {mx, bottom + 0.08}}, {0.0, 1.0, 0.0}, 0.10 * f.frown,
        0.06);
  }

  // Horizontal forehead lines (AU1+2): three furrows above the brows that follow their
  // (flattened) arch, each as deep at a place as the brow point below it rose, with
  // the ridge of bunched skin above each furrow catching the light.
  bool forehead = false;
  for (double d : f.forehead) forehead = forehead || d > 0;
  if (forehead) {
    double mean_y = 0;
    for (int i = kBrowLOuter; i <= kBrowROuter; ++i) mean_y += s[i].y / 10.0;
    const double mid_x = 0.5 * (s[kBrowLInner].x + s[kBrowRInner].x);
    const double offsets[3] = {0.32, 0.58, 0.84}, strength[3] = {1.0, 0.85, 0.6}, narrow[3] = {0.92, 0.82, 0.70};
    // A slight wave along each line and a tilt between them, so they are not ruled.
    const double wave[3] = {0.012, -0.015, 0.010};
    for (int k = 0; k < 3; ++k) {
      std::vector<Vec2> line;
      std::vector<double> depth;
      for (int i = kBrowLOuter; i <= kBrowROuter; ++i) {
        const double x = mid_x + narrow[k] * (s[i].x - mid_x);
        const double ripple = wave[k] * std::sin(2.6 * x + k);
        line.push_back({x, mean_y + offsets[k] + 0.5 * (s[i].y - mean_y) + ripple});
        const int from_outer = i <= kBrowLInner ? i : kBrowROuter - i;  // 0..4
        depth.push_back(from_outer == 0 ? 0.0 : f.forehead[static_cast<std::size_t>(i)] * (from_outer == 1 ? 0.6 : 1.0));
        if (i == kBrowLInner) {  // the middle of the forehead, between the inner brows
          line.push_back({mid_x, mean_y + offsets[k] + 0.5 * (0.5 * (s[kBrowLInner].y + s[kBrowRInner].y) - mean_y)});
          depth.push_back(0.5 * (f.forehead[kBrowLInner] + f.forehead[kBrowRInner]));
        }
      }
      std::vector<Vec2> ridge = line;
      for (Vec2& p : ridge) p.y += 0.10;
      add(c, line, depth, -0.22 * strength[k], 0.042);
      add(c, ridge, depth, 0.06 * strength[k], 0.06);
    }
  }

  // Brows lowered over the eyes (AU4) shade the upper lids: the eyes look deep-set.
  if (f.brow_shadow > 0) {
    for (double side : sides) {
      const Vec2 inner = s[side < 0 ? kEyeLInner : kEyeRInner];
      const Vec2 top = s[side < 0 ? kEyeLTop : kEyeRTop];
      const Vec2 outer = s[side < 0 ? kEyeLOuter : kEyeROuter];
      add(c, {inner + Vec2{side * 0.02, 0.11}, top + Vec2{0, 0.09}, outer + Vec2{side * 0.02, 0.09}}, {0.7, 1.0, 0.5},
          -0.22 * f.brow_shadow, 0.08);
    }
  }

  // Nose wrinkles (AU9): transverse lines at the root of the nose and oblique "bunny
  // lines" down its sides.
  if (f.nose > 0) {
    const double mx = 0.5 * (s[kEyeLInner].x + s[kEyeRInner].x);
    for (double y : {1.06, 0.95})
      add(c, {{mx - 0.16, y + 0.02}, {mx, y - 0.02}, {mx + 0.16, y + 0.02}}, {0.0, 1.0, 0.0}, -0.24 * f.nose, 0.035);
    for (double side : sides) {
      add(c, {{mx + side * 0.30, 0.92}, {mx + side * 0.25, 0.77}, {mx + side * 0.20, 0.62}}, {0.0, 1.0, 0.2},
          -0.30 * f.nose, 0.035);
      add(c, {{mx + side * 0.37, 0.80}, {mx + side * 0.31, 0.66}, {mx + side * 0.26, 0.52}}, {0.0, 1.0, 0.0},
          -0.22 * f.nose, 0.032);
    }
    add(c, {{mx, 0.86}, {mx, 0.56}}, {1.0, 0.0}, 0.06 * f.nose, 0.07);
  }

  // Nasolabial folds: from the nose's wing, bowed toward the cheek, to beside and below
  // the synthesized mouth corner; the cheek above them bulges (highlight).
  if (f.nasolabial > 0) {
    for (double side : sides) {
      const Vec2 corner = s[side < 0 ? kMouthL : kMouthR];
      const Vec2 a{side * 0.47, -0.05};
      const Vec2 e = corner + Vec2{side * 0.22, -0.12};
      const Vec2 m = 0.5 * (a + e) + Vec2{side * 0.06, 0.02};
      const std::vector<Vec2> fold = {a, 0.5 * (a + m), m, 0.5 * (m + e), e};
      add(c, fold, {0.2, 0.8, 1.0, 0.7, 0.0}, -0.30 * f.nasolabial, 0.06);
      std::vector<Vec2> cheek = fold;
      for (Vec2& p : cheek) p += Vec2{side * 0.13, 0.02};
      add(c, cheek, {0.0, 0.8, 1.0, 0.6, 0.0}, 0.10 * f.nasolabial, 0.10);
    }
  }

  // Crow's feet and the raised cheek (AU6, with a smile's AU12).
  if (f.smile > 0) {
    for (double side : sides) {
      const Vec2 o = s[side < 0 ? kEyeLOuter : kEyeROuter] + Vec2{side * 0.08, 0.0};
      for (const auto& [y0, y1] : {std::pair{0.06, 0.16}, std::pair{0.0, 0.02}, std::pair{-0.05, -0.15}})
        add(c, {o + Vec2{side * 0.02, y0}, o + Vec2{side * 0.12, 0.5 * (y0 + y1)}, o + Vec2{side * 0.24, y1}},
            {0.3, 1.0, 0.0}, -0.35 * f.smile, 0.022);
      add(c, {{side * 0.75, 0.50}, {side * 1.05, 0.42}}, {1.0, 1.0}, 0.10 * f.smile, 0.16);
    }
  }

  // The crease under the lower lid, pushed up by a raised cheek (AU6) or a tightened
  // lid (AU7); the skin below it bulges.
  const double lid = std::max(f.lids, 0.8 * f.smile);
  if (lid > 0) {
    for (double side : sides) {
      const Vec2 inner = s[side < 0 ? kEyeLInner : kEyeRInner];
      const Vec2 bottom = s[side < 0 ? kEyeLBottom : kEyeRBottom];
      const Vec2 outer = s[side < 0 ? kEyeLOuter : kEyeROuter];
      const std::vector<Vec2> crease = {inner + Vec2{side * 0.06, -0.09}, bottom + Vec2{0, -0.12},
                                        outer + Vec2{-side * 0.04, -0.10}};
      add(c, crease, {0.2, 1.0, 0.3}, -0.30 * lid, 0.03);
      std::vector<Vec2> bulge = crease;
      for (Vec2& p : bulge) p.y -= 0.08;
      add(c, bulge, {0.0, 1.0, 0.0}, 0.07 * lid, 0.05);
    }
  }

  // The mentolabial crease deepened by a chin pushed up (AU17), the chin boss below it.
  if (f.chin > 0) {
    const Vec2 m = s[kLipLowerMid] + Vec2{0, -0.20};
    add(c, {m + Vec2{-0.26, 0.06}, m + Vec2{-0.13, 0.01}, m, m + Vec2{0.13, 0.01}, m + Vec2{0.26, 0.06}},
        {0.0, 0.8, 1.0, 0.8, 0.0}, -0.35 * f.chin, 0.04);
    add(c, {m + Vec2{-0.10, -0.22}, m + Vec2{0.10, -0.22}}, {1.0, 1.0}, 0.08 * f.chin, 0.12);
  }

  // Mouth corners pulled down (AU15): a shadow running down and out from each corner,
  // the bulge beside it.
  if (f.corners_down > 0) {
    for (double side : sides) {
      const Vec2 k = s[side < 0 ? kMouthL : kMouthR];
      add(c, {k + Vec2{side * 0.03, -0.04}, k + Vec2{side * 0.07, -0.17}, k + Vec2{side * 0.10, -0.30}},
          {0.5, 1.0, 0.0}, -0.35 * f.corners_down, 0.035);
      add(c, {k + Vec2{side * 0.10, -0.02}, k + Vec2{side * 0.14, -0.15}}, {1.0, 0.0}, 0.08 * f.corners_down, 0.05);
    }
  }
  return c;
}

/// Ratio offsets below this (in 1/255) draw nothing.
constexpr double kInvisible = 0.5 / 255.0;
/// A fold's influence ends at this many half-widths (exp(-9) ~ 1e-4).
constexpr double kReach = 3.0;

}  // namespace

FoldDepths measure_fold_depths(const Shape& neutral, const Shape& synthesized) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size() || synthesized.size() != schema.size())
    throw DataError("expression texture: " + std::to_string(neutral.size()) + " neutral and " +
                    std::to_string(synthesized.size()) + " synthesized points for a schema of " +
                    std::to_string(schema.size()));
  const std::vector<double> d = normalized_displacement(neutral, synthesized, schema);
  const auto dx = [&](int i) { return d[2 * static_cast<std::size_t>(i)]; };
  const auto dy = [&](int i) { return d[2 * static_cast<std::size_t>(i) + 1]; };

  FoldDepths f;
  const double inward = 0.5 * (dx(kBrowLInner) - dx(kBrowRInner));
  // The corrugator (AU4) draws the brows together and folds the skin between them;
  // lowering alone (AU9's procerus) folds the root of the nose instead (f.nose).
  f.frown = ramp(inward, 0.02, 0.15);
  double brows_down = 0;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8}) brows_down -= dy(i) / 8;
  f.brow_shadow = ramp(brows_down, 0.03, 0.18);
  for (int i = kBrowLOuter; i <= kBrowROuter; ++i) f.forehead[static_cast<std::size_t>(i)] = ramp(dy(i), 0.03, 0.20);
  const double corner_up = 0.5 * (dy(kMouthL) + dy(kMouthR));
  const double corner_out = 0.5 * (-dx(kMouthL) + dx(kMouthR));
  // A dropping jaw takes the corners down with it (surprise's AU26): that is not AU15.
  const double jaw = std::max(0.0, -dy(kLipInnerLower));
  f.smile = ramp(corner_up, 0.03, 0.16);
  f.corners_down = ramp(-corner_up - 0.4 * jaw, 0.03, 0.13);
  const double lip_raise = (dy(kLipUpperL) + dy(kLipUpperMid) + dy(kLipUpperR)) / 3;
  f.nose = ramp(lip_raise - std::max(0.0, corner_up), 0.04, 0.15);
  f.nasolabial = std::max({f.nose, f.smile, 0.6 * ramp(corner_out, 0.05, 0.18)});
  f.lids = ramp(0.5 * (dy(kEyeLBottom) + dy(kEyeRBottom)), 0.015, 0.07);
  f.chin = ramp((dy(kLipLowerR) + dy(kLipLowerMid) + dy(kLipLowerL)) / 3, 0.02, 0.09);
  return f;
}

ImageLayer draw_expression_texture(const FaceRig& rig, const Shape& synthesized) {
  const FoldDepths depths = measure_fold_depths(rig.neutral, synthesized);
  if (!depths.any() || rig.width <= 0 || rig.height <= 0) return {};
  const FaceFrame frame = FaceFrame::of(synthesized);
  const std::vector<Crease> creases = fold_creases(depths, frame.to_normalized(synthesized));

  // Each crease's reach in pixels, and their union (clipped to the photo): the layer.
  struct Box {
    int x0, y0, x1, y1;  // inclusive-exclusive
  };
  std::vector<Box> boxes;
  Box all{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
          std::numeric_limits<int>::min()};
  for (const Crease& crease : creases) {
    Vec2 lo{std::numeric_limits<double>::max()}, hi{std::numeric_limits<double>::lowest()};
    const double r = kReach * crease.half_width;
    for (const Vec2& p : crease.points)
      for (const Vec2& corner : {p + Vec2{-r, -r}, p + Vec2{r, -r}, p + Vec2{-r, r}, p + Vec2{r, r}}) {
        const Vec2 px = frame.from_normalized(corner);
        lo = glm::min(lo, px), hi = glm::max(hi, px);
      }
    Box b{std::max(0, static_cast<int>(std::floor(lo.x))), std::max(0, static_cast<int>(std::floor(lo.y))),
          std::min(rig.width, static_cast<int>(std::ceil(hi.x)) + 1),
          std::min(rig.height, static_cast<int>(std::ceil(hi.y)) + 1)};
    if (b.x0 >= b.x1 || b.y0 >= b.y1) b = {0, 0, 0, 0};
    boxes.push_back(b);
    if (b.x0 < b.x1) {
      all.x0 = std::min(all.x0, b.x0), all.y0 = std::min(all.y0, b.y0);
      all.x1 = std::max(all.x1, b.x1), all.y1 = std::max(all.y1, b.y1);
    }
  }
  if (all.x0 >= all.x1 || all.y0 >= all.y1) return {};
  const int w = all.x1 - all.x0, h = all.y1 - all.y0;

  // The ratio offsets, summed over the creases (pixel centres, as the warp samples).
  std::vector<double> shade(static_cast<std::size_t>(w) * h, 0.0);
  for (std::size_t k = 0; k < creases.size(); ++k) {
    const Crease& crease = creases[k];
    const Box& b = boxes[k];
    const double reach2 = kReach * kReach * crease.half_width * crease.half_width;
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = b.x0; x < b.x1; ++x) {
        const Vec2 n = frame.to_normalized(Vec2{x + 0.5, y + 0.5});
        double best = std::numeric_limits<double>::max(), depth = 0;
        for (std::size_t i = 0; i + 1 < crease.points.size(); ++i) {
          const Vec2 a = crease.points[i], ab = crease.points[i + 1] - a;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(glm::dot(n - a, ab) / len2, 0.0, 1.0) : 0.0;
          const Vec2 q = a + t * ab;
          const double d2 = glm::dot(n - q, n - q);
          if (d2 < best) best = d2, depth = (1 - t) * crease.depth[i] + t * crease.depth[i + 1];
        }
        if (best >= reach2) continue;
        shade[static_cast<std::size_t>(y - all.y0) * w + (x - all.x0)] +=
            depth * std::exp(-best / (crease.half_width * crease.half_width));
      }
  }

  ImageLayer layer{Image(w, h, 4, 0), all.x0, all.y0};
  bool drawn = false;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Shadows to a ratio of 0.35 at most, highlights to 1.25: folds, not ink.
      const double s = std::clamp(shade[static_cast<std::size_t>(y) * w + x], -0.65, 0.25);
      if (std::abs(s) < kInvisible) continue;
      const std::uint8_t v = s < 0 ? 0 : 255;
      layer.rgba.at(x, y, 0) = layer.rgba.at(x, y, 1) = layer.rgba.at(x, y, 2) = v;
      layer.rgba.at(x, y, 3) = static_cast<std::uint8_t>(std::lround(std::abs(s) * 255.0));
      drawn = drawn || layer.rgba.at(x, y, 3) > 0;
    }
  if (!drawn) return {};
  return layer;
}

}  // namespace mien
