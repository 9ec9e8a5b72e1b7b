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
#include "lid_raise.h"
#include "skin_relief.h"
#include "smoothstep.h"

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
  /// false: the soft line above. true: a skin fold lit from above, across its line
  /// (signed distance d, positive above): the crease's dark line, the downward-facing
  /// slope of the bulge above it in shade, that bulge's lit crest, and the lit lip
  /// below (fold_profile); depth is then the fold's darkness, positive.
  bool fold = false;
  /// Multiplied by the photo's bare-skin mask (skin_relief.h): no lines over hair.
  bool on_skin = false;
  double reach() const { return (fold ? 6.5 : 3.0) * half_width; }
};

void add(std::vector<Crease>& out, std::vector<Vec2> points, std::vector<double> depth, double scale,
         double half_width, bool fold = false, bool on_skin = false) {
  MIEN_ASSERT(points.size() == depth.size() && points.size() >= 2, "a crease has 2 or more vertices, one depth each");
  if (scale == 0) return;
  for (double& d : depth) d *= scale;
  out.push_back({std::move(points), std::move(depth), half_width, fold, on_skin});
}

/// The ratio offset across a fold of half-width w at signed distance d (above > 0),
/// per unit of darkness: -1 at the line.
double fold_profile(double d, double w) {
  const auto g = [](double x) { return std::exp(-x * x); };
  return -g(d / w) - 0.3 * g((d - 1.7 * w) / (1.3 * w)) + 0.45 * g((d - 3.6 * w) / (1.8 * w)) +
         0.2 * g((d + 1.7 * w) / w);
}

/// A face's own small irregularities (where its forehead lines break, how they wave):
/// deterministic per neutral face, so a face keeps its lines from frame to frame.
class FaceNoise {
 public:
  explicit FaceNoise(const Shape& neutral) {
    std::uint64_t h = 1469598103934665603ull;
    for (const Vec2& p : neutral)
      for (double v : {p.x, p.y}) h = (h ^ static_cast<std::uint64_t>(std::llround(v * 4))) * 1099511628211ull;
    state_ = h | 1;
  }
  /// Uniform in [0, 1).
  double next() {
    state_ ^= state_ << 13, state_ ^= state_ >> 7, state_ ^= state_ << 17;
    return static_cast<double>(state_ >> 11) / 9007199254740992.0;
  }

 private:
  std::uint64_t state_;
};

/// A brow quantity at x along the face (normalized): piecewise linear through the ten
/// brow points (FCP30 0-9, image-left to right), held at the ends.
double along_brows(const Shape& s, const std::array<double, 10>& value, double x) {
  if (x <= s[kBrowLOuter].x) return value[0];
  for (int i = kBrowLOuter; i < kBrowROuter; ++i) {
    const double xa = s[i].x, xb = s[i + 1].x;
    if (x <= xb) {
      const double t = xb > xa ? (x - xa) / (xb - xa) : 0.5;
      return value[static_cast<std::size_t>(i)] * (1 - t) + value[static_cast<std::size_t>(i) + 1] * t;
    }
  }
  return value[9];
}

std::array<double, 10> brow_heights(const Shape& s) {
  std::array<double, 10> y{};
  for (int i = kBrowLOuter; i <= kBrowROuter; ++i) y[static_cast<std::size_t>(i)] = s[i].y;
  return y;
}

using detail::smoothstep;

/// Horizontal forehead lines (AU1+2), drawn as a real forehead folds: three or four
/// furrows at irregular spacing above the brows, each following the brow arch (the
/// higher ones flatter), waving a little, broken into segments of different length,
/// fading toward the temples; each as deep at a place as the brow below it rose. The
/// face's own noise sets spacing, waves and breaks; `scale` (from the photo's own
/// creases, skin_relief.h) sets how deep the furrows are on this face.
void forehead_lines(const FoldDepths& f, const Shape& s, FaceNoise& noise, double scale, std::vector<Crease>& c) {
  bool any = false;
  for (double d : f.forehead) any = any || d > 0;
  if (!any || scale <= 0) return;
  const std::array<double, 10> brow_y = brow_heights(s);
  double mean_y = 0;
  for (double y : brow_y) mean_y += y / 10.0;
  const double mid_x = 0.5 * (s[kBrowLInner].x + s[kBrowRInner].x);
  const double left_span = mid_x - s[kBrowLOuter].x, right_span = s[kBrowROuter].x - mid_x;
  const int lines = noise.next() < 0.5 ? 3 : 4;
  double offset = 0.27 + 0.06 * noise.next();
  constexpr double kTwoPi = 6.283185307179586;
  for (int k = 0; k < lines; ++k) {
    const double strength = std::array<double, 4>{1.0, 0.8, 0.55, 0.35}[static_cast<std::size_t>(k)] *
                            (0.85 + 0.3 * noise.next());
    const double extent = (0.97 - 0.1 * k) * (0.92 + 0.1 * noise.next());
    const double arch = std::max(0.15, 0.8 - 0.2 * k);
    const double shift = 0.06 * (noise.next() - 0.5);
    const double a1 = 0.008 + 0.010 * noise.next(), f1 = 2.5 + 2.5 * noise.next(), p1 = kTwoPi * noise.next();
    const double a2 = 0.003 + 0.004 * noise.next(), f2 = 8.0 + 6.0 * noise.next(), p2 = kTwoPi * noise.next();
    const double g1 = 3.0 + 3.0 * noise.next(), q1 = kTwoPi * noise.next();
    const double g2 = 7.0 + 5.0 * noise.next(), q2 = kTwoPi * noise.next();
    const double width = 0.022 + 0.008 * noise.next();
    constexpr int kVertices = 25;
    std::vector<Vec2> line;
    std::vector<double> depth;
    for (int v = 0; v < kVertices; ++v) {
      const double u = -1.0 + 2.0 * v / (kVertices - 1);
      const double x = mid_x + shift + u * extent * (u < 0 ? left_span : right_span);
      const double wave = a1 * std::sin(f1 * x + p1) + a2 * std::sin(f2 * x + p2);
      line.push_back({x, mean_y + offset + arch * (along_brows(s, brow_y, x) - mean_y) + wave});
      const double taper = 1.0 - smoothstep(0.45, 1.0, std::abs(u));
      const double broken = 0.3 + 0.7 * smoothstep(0.28, 0.62, 0.5 + 0.32 * std::sin(g1 * x + q1) + 0.18 * std::sin(g2 * x + q2));
      depth.push_back(along_brows(s, f.forehead, x) * taper * broken);
    }
    add(c, std::move(line), std::move(depth), 0.40 * strength * scale, width, true, true);
    offset += 0.21 + 0.09 * noise.next();
  }
}

/// The folds of `f` on a face whose synthesized FCPs in their own normalized frame are
/// `s`. Places are from the London faces' mean neutral layout (inner eye corners at
/// x = -0.5, 0.5 on the eye line y = 1; brows 0.35-0.75 above it; mouth corners at
/// (-0.69, -0.82), (0.70, -0.81); the nose's wings at about (+-0.44, -0.1)) and move
/// with the synthesized points they hang from.
std::vector<Crease> fold_creases(const FoldDepths& f, const Shape& s, FaceNoise& noise, double line_scale) {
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

  // Horizontal forehead lines (AU1+2): forehead_lines.
  forehead_lines(f, s, noise, line_scale, c);

  // Brows lowered over the eyes (AU4) shade the upper lids: the eyes look deep-set.
  // Lowered further (f.deep_set), the brow's soft tissue, pushed down and forward over
  // the orbit's rim, overhangs the lid, and under light from the front and above the
  // lid's skin, the top of the eye itself (lashes, upper iris and sclera) and the hollow
  // between the inner eye corner and the bridge of the nose fall into its shade: the
  // dark, deep-set eyes of a frown. Measured (observer, 20 London subjects, angry = 1):
  // the lids' shade alone left human's recogniser at 50% angry (mean p 0.44); with the
  // eyes and the hollows 60% (0.49), face-api unchanged (65%, 0.66).
  if (f.brow_shadow > 0) {
    for (double side : sides) {
      const Vec2 inner = s[side < 0 ? kEyeLInner : kEyeRInner];
      const Vec2 top = s[side < 0 ? kEyeLTop : kEyeRTop];
      const Vec2 outer = s[side < 0 ? kEyeLOuter : kEyeROuter];
      // The upper lid, deepest under the brow's head (AU4 lowers the inner end most).
      add(c, {inner + Vec2{side * 0.02, 0.11}, top + Vec2{0, 0.09}, outer + Vec2{side * 0.02, 0.09}}, {0.7, 1.0, 0.5},
          -(0.22 * f.brow_shadow + 0.38 * f.deep_set), 0.08);
      if (f.deep_set <= 0) continue;
      // The top of the eye, under the lid's edge.
      add(c, {inner + Vec2{side * 0.05, 0.0}, top + Vec2{0, -0.03}, outer + Vec2{-side * 0.05, 0.0}}, {0.6, 1.0, 0.6},
          -0.40 * f.deep_set, 0.05);
      // The hollow beside the inner eye corner, toward the nose.
      add(c, {inner + Vec2{-side * 0.06, 0.16}, inner + Vec2{-side * 0.06, -0.02}}, {1.0, 0.4}, -0.40 * f.deep_set,
          0.06);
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
    // The nose's wings drawn up (AU9/10): the groove where each wing meets the cheek
    // deepens around the wing's outer edge. Placed at the London mean wing (about
    // (+-0.44, -0.1)), lifted as the derived nose points lift with the upper lip.
    for (double side : sides) {
      const double lift = 0.12 * f.nose;
      add(c, {{mx + side * 0.34, 0.10 + lift}, {mx + side * 0.47, 0.02 + lift}, {mx + side * 0.51, -0.10 + lift},
              {mx + side * 0.43, -0.22 + lift}},
          {0.0, 0.8, 1.0, 0.3}, -0.40 * f.nose, 0.03);
    }
  }

  // Nasolabial folds: from above the nose's wing, bowed out toward the cheek, to beside
  // and below the synthesized mouth corner. A fold lit from the front: the crease, the
  // cheek's slope toward it in shade, the cheek bulging above it (the profile's
  // "above" side is made the lateral one).
  if (f.nasolabial > 0) {
    for (double side : sides) {
      const Vec2 corner = s[side < 0 ? kMouthL : kMouthR];
      const Vec2 a{side * 0.50, 0.02};
      const Vec2 e = corner + Vec2{side * 0.20, -0.17};
      const Vec2 m = 0.5 * (a + e) + Vec2{side * 0.11, 0.03};
      std::vector<Vec2> fold;
      for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
        fold.push_back((1 - t) * (1 - t) * a + 2 * t * (1 - t) * m + t * t * e);
      std::vector<double> depth = {0.3, 0.9, 1.0, 0.75, 0.0};
      if (side < 0) std::reverse(fold.begin(), fold.end()), std::reverse(depth.begin(), depth.end());
      // Wide and soft rather than deep: a narrow dark crease read as drawn on (London
      // 026, 043).
      add(c, fold, depth, (0.22 + 0.20 * f.nose) * f.nasolabial, 0.046, true);
    }
  }

  // AU6, the cheek raise of a felt smile: the cheeks' apples rounded and lit, shaded
  // beneath toward the jaw; crow's feet fanning from the outer eye corners, each face's
  // of its own length.
  if (f.smile > 0) {
    for (double side : sides) {
      add(c, {{side * 0.86, 0.42}, {side * 1.08, 0.34}}, {1.0, 1.0}, 0.07 * f.smile, 0.20);
      add(c, {{side * 0.92, -0.08}, {side * 1.22, 0.12}, {side * 1.42, 0.42}}, {0.5, 1.0, 0.3}, -0.07 * f.smile, 0.14);
      const Vec2 o = s[side < 0 ? kEyeLOuter : kEyeROuter] + Vec2{side * 0.07, 0.0};
      for (double angle : {0.45, 0.12, -0.22, -0.55}) {
        const double length = 0.15 + 0.10 * noise.next(), bend = -0.06 * noise.next();
        const double a = angle + 0.08 * (noise.next() - 0.5);
        const Vec2 dir{side * std::cos(a), std::sin(a)};
        const Vec2 normal{-dir.y * side, dir.x * side};
        add(c, {o + 0.1 * length * dir, o + 0.55 * length * dir + 0.3 * bend * normal, o + length * dir + bend * normal},
            {0.4, 1.0, 0.0}, -(0.26 + 0.08 * noise.next()) * f.smile, 0.017);
      }
    }
  }

  // The lower lid pushed up by a raised cheek (AU6) or a tightened lid (AU7): the lid's
  // roll of skin under the lashes catches the light, a soft crease below it follows the
  // lid's curve.
  const double lid = std::max(f.lids, 0.9 * f.smile);
  if (lid > 0) {
    for (double side : sides) {
      const Vec2 inner = s[side < 0 ? kEyeLInner : kEyeRInner];
      const Vec2 bottom = s[side < 0 ? kEyeLBottom : kEyeRBottom];
      const Vec2 outer = s[side < 0 ? kEyeLOuter : kEyeROuter];
      const Vec2 control = 2.0 * bottom - 0.5 * (inner + outer);  // the curve passes through bottom
      std::vector<Vec2> crease, roll;
      std::vector<double> depth;
      for (int k = 0; k <= 8; ++k) {
        const double t = k / 8.0, bump = 4 * t * (1 - t);
        const Vec2 p = (1 - t) * (1 - t) * inner + 2 * t * (1 - t) * control + t * t * outer;
        crease.push_back(p + Vec2{0, -(0.06 + 0.07 * bump)});
        roll.push_back(p + Vec2{0, -(0.03 + 0.025 * bump)});
        depth.push_back(0.15 + 0.85 * bump);
      }
      add(c, crease, depth, -0.17 * lid, 0.026);
      add(c, roll, depth, 0.06 * lid, 0.028);
    }
  }

  // The mentolabial crease deepened by a chin pushed up (AU17), the chin boss below it.
  if (f.chin > 0) {
    const Vec2 m = s[kLipLowerMid] + Vec2{0, -0.20};
    add(c, {m + Vec2{-0.26, 0.06}, m + Vec2{-0.13, 0.01}, m, m + Vec2{0.13, 0.01}, m + Vec2{0.26, 0.06}},
        {0.0, 0.8, 1.0, 0.8, 0.0}, -0.35 * f.chin, 0.04);
    add(c, {m + Vec2{-0.10, -0.22}, m + Vec2{0.10, -0.22}}, {1.0, 1.0}, 0.08 * f.chin, 0.12);
  }

  // Lips stretched sideways (AU20, fear): the skin beside each corner bunches into a
  // short near-vertical crease, the "tension dimple", with the skin beside it lit.
  if (f.stretch > 0) {
    for (double side : sides) {
      const Vec2 k = s[side < 0 ? kMouthL : kMouthR];
      add(c, {k + Vec2{side * 0.10, 0.10}, k + Vec2{side * 0.12, -0.01}, k + Vec2{side * 0.11, -0.13}},
          {0.2, 1.0, 0.1}, -0.24 * f.stretch, 0.03);
      add(c, {k + Vec2{side * 0.18, 0.08}, k + Vec2{side * 0.19, -0.10}}, {1.0, 0.3}, 0.07 * f.stretch, 0.05);
    }
  }

  // Mouth corners pulled down (AU15): a shadow running down and out from each corner,
  // the bulge beside it. Soft and wide: the skin folds over a rounded bulge, and a
  // narrow dark stroke read as drawn on (London 026, 043).
  if (f.corners_down > 0) {
    for (double side : sides) {
      const Vec2 k = s[side < 0 ? kMouthL : kMouthR];
      add(c, {k + Vec2{side * 0.03, -0.04}, k + Vec2{side * 0.07, -0.17}, k + Vec2{side * 0.10, -0.30}},
          {0.5, 1.0, 0.0}, -0.24 * f.corners_down, 0.055);
      add(c, {k + Vec2{side * 0.12, -0.02}, k + Vec2{side * 0.16, -0.15}}, {1.0, 0.0}, 0.06 * f.corners_down, 0.07);
    }
  }
  return c;
}

/// Ratio offsets below this (in 1/255) draw nothing.
constexpr double kInvisible = 0.5 / 255.0;
/// A skin shadow's colour as a fraction of the lit skin's, per channel (R, G, B): red
/// light travels furthest under the skin, so the red channel darkens least.
constexpr std::array<double, 3> kShadowTint = {0.50, 0.36, 0.32};
constexpr std::array<double, 3> kLuma = {0.299, 0.587, 0.114};

/// How much the photo's own forehead creases deepen at a full brow raise: a crease 5%
/// darker than the skin around it at rest becomes 5% x (1 + kDeepen) darker.
constexpr double kDeepen = 3.0;

/// How deep the drawn forehead lines are on this face: a smooth young forehead folds in
/// fainter lines than one that is lined at rest (roughness, skin_relief.h). 1 without
/// a photo.
double forehead_line_scale(const detail::ForeheadSkin& skin) {
  if (skin.empty()) return 1.0;
  return 0.8 + 0.4 * smoothstep(0.0005, 0.003, skin.roughness);
}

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
  // lowering alone (AU9's procerus) folds the root of the nose instead (f.nose). Inner
  // brows that rise as they come together (AU1+4, sad and fear) fold the skin between
  // them less deeply and into the middle of the forehead instead (Ekman & Friesen), so
  // their rise takes half its amount off the pull: a linear combination of the motions,
  // so the depth stays a non-decreasing ramp along each slider.
  const double inner_rise = std::max(0.0, 0.5 * (dy(kBrowLInner) + dy(kBrowRInner)));
  f.frown = ramp(inward - 0.5 * inner_rise, 0.02, 0.15);
  double brows_down = 0;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8}) brows_down -= dy(i) / 8;
  f.brow_shadow = ramp(brows_down, 0.03, 0.18);
  // The overhang's deeper shade starts past the small lowering a smile shows (the
  // London smiles' mean: 0.05 base), so a smile's eyes stay lit.
  f.deep_set = ramp(brows_down, 0.055, 0.15);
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
  f.stretch = ramp(corner_out, 0.05, 0.18) * (1 - f.smile);
  const double lid_rise = 0.5 * (dy(kEyeLBottom) + dy(kEyeRBottom));
  f.lids = ramp(lid_rise, 0.015, 0.07);
  f.eye_narrowing = detail::lid_raise_amount(f.smile, lid_rise);
  f.chin = ramp((dy(kLipLowerR) + dy(kLipLowerMid) + dy(kLipLowerL)) / 3, 0.02, 0.09);
  return f;
}

namespace {

/// The folds' shading layer (black and white, straight alpha).
ImageLayer draw_folds(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face,
                      const FoldDepths& depths) {
  const Shape& synthesized = face.points;
  const bool photo = !neutral_photo.empty() && neutral_photo.width == rig.width && neutral_photo.height == rig.height;
  bool raised = false;
  for (double d : depths.forehead) raised = raised || d > 0;
  // The photo's forehead, read only when the brows rise (the one place it is used).
  const detail::ForeheadSkin skin = photo && raised ? detail::read_forehead(neutral_photo, rig.neutral) : detail::ForeheadSkin{};
  FaceNoise noise(rig.neutral);
  const FaceFrame frame = FaceFrame::of(synthesized);
  const Shape normalized = frame.to_normalized(synthesized);
  const std::vector<Crease> creases = fold_creases(depths, normalized, noise, forehead_line_scale(skin));

  // Each crease's reach in pixels, and their union (clipped to the photo): the layer.
  struct Box {
    int x0, y0, x1, y1;  // inclusive-exclusive
  };
  std::vector<Box> boxes;
  Box all{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
          std::numeric_limits<int>::min()};
  for (const Crease& crease : creases) {
    Vec2 lo{std::numeric_limits<double>::max()}, hi{std::numeric_limits<double>::lowest()};
    const double r = crease.reach();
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

  // Where each layer pixel came from in the photo, for the skin mask and the photo's
  // own creases (only when the forehead lines are drawn on a photo).
  const detail::WarpInverse source =
      skin.empty() ? detail::WarpInverse{} : detail::invert_warp(rig.mesh, face.moved, all.x0, all.y0, all.x1, all.y1);
  std::vector<double> mask;
  if (!skin.empty()) {
    mask.assign(static_cast<std::size_t>(w) * h, 1.0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Vec2 src;
        if (source.at(all.x0 + x, all.y0 + y, src)) mask[static_cast<std::size_t>(y) * w + x] = skin.skin_at(src);
      }
  }

  // The ratio offsets, summed over the creases (pixel centres, as the warp samples).
  std::vector<double> shade(static_cast<std::size_t>(w) * h, 0.0);
  for (std::size_t k = 0; k < creases.size(); ++k) {
    const Crease& crease = creases[k];
    const Box& b = boxes[k];
    const double reach2 = crease.reach() * crease.reach();
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = b.x0; x < b.x1; ++x) {
        const Vec2 n = frame.to_normalized(Vec2{x + 0.5, y + 0.5});
        double best = std::numeric_limits<double>::max(), depth = 0, side = 0;
        for (std::size_t i = 0; i + 1 < crease.points.size(); ++i) {
          const Vec2 a = crease.points[i], ab = crease.points[i + 1] - a;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(glm::dot(n - a, ab) / len2, 0.0, 1.0) : 0.0;
          const Vec2 q = a + t * ab;
          const double d2 = glm::dot(n - q, n - q);
          if (d2 < best) {
            best = d2, depth = (1 - t) * crease.depth[i] + t * crease.depth[i + 1];
            side = ab.x * (n.y - a.y) - ab.y * (n.x - a.x);  // > 0: above a left-to-right line
          }
        }
        if (best >= reach2 || depth == 0) continue;
        const std::size_t at = static_cast<std::size_t>(y - all.y0) * w + (x - all.x0);
        const double hw = crease.half_width;
        double v = crease.fold ? depth * fold_profile(side >= 0 ? std::sqrt(best) : -std::sqrt(best), hw)
                               : depth * std::exp(-best / (hw * hw));
        if (crease.on_skin && !mask.empty()) v *= mask[at];
        shade[at] += v;
      }
  }

  // The photo's own forehead creases deepen where the brows rise (skin_relief.h): the
  // furrows it shows at rest are where this face folds.
  if (!skin.empty()) {
    const std::array<double, 10> brow_y = brow_heights(normalized);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Vec2 src;
        if (!source.at(all.x0 + x, all.y0 + y, src)) continue;
        const double valley = skin.valley_at(src);
        if (valley <= 0) continue;
        const Vec2 n = frame.to_normalized(Vec2{all.x0 + x + 0.5, all.y0 + y + 0.5});
        const double above = n.y - along_brows(normalized, brow_y, n.x);
        const double rise = along_brows(normalized, depths.forehead, n.x) * smoothstep(0.12, 0.3, above) *
                            (1 - smoothstep(1.3, 1.7, above));
        shade[static_cast<std::size_t>(y) * w + x] -= kDeepen * rise * valley;
      }
  }

  // A shadow in skin is not grey: light scattered under the skin leaves it redder
  // than the lit skin around it. On a colour photo each shadow pixel is drawn in the
  // colour the photo has there darkened per channel (kShadowTint), at the alpha that
  // gives the ratio's luma, so over that colour "over" multiplies each channel by its
  // own ratio (red least) and never lightens anything; without a photo (or on a grey
  // one) in black, one ratio for every channel.
  const bool tinted = photo && neutral_photo.channels >= 3;
  const detail::WarpInverse colour_source =
      !tinted ? detail::WarpInverse{}
              : (skin.empty() ? detail::invert_warp(rig.mesh, face.moved, all.x0, all.y0, all.x1, all.y1) : source);

  ImageLayer layer{Image(w, h, 4, 0), all.x0, all.y0};
  bool drawn = false;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Shadows to a ratio of 0.35 at most, highlights to 1.25: folds, not ink.
      const double s = std::clamp(shade[static_cast<std::size_t>(y) * w + x], -0.65, 0.25);
      if (std::abs(s) < kInvisible) continue;
      Vec2 src;
      if (s < 0 && tinted && colour_source.at(all.x0 + x, all.y0 + y, src)) {
        const int sx = std::clamp(static_cast<int>(src.x), 0, neutral_photo.width - 1);
        const int sy = std::clamp(static_cast<int>(src.y), 0, neutral_photo.height - 1);
        double lit = 0, dark = 0;
        for (int k = 0; k < 3; ++k) {
          const double c = neutral_photo.at(sx, sy, k), t = c * kShadowTint[static_cast<std::size_t>(k)];
          lit += kLuma[static_cast<std::size_t>(k)] * c, dark += kLuma[static_cast<std::size_t>(k)] * t;
          layer.rgba.at(x, y, k) = static_cast<std::uint8_t>(std::lround(t));
        }
        // Over the colour c, alpha a gives luma ratio 1 - a (1 - dark / lit).
        const double a = lit > 1 ? std::min(1.0, -s / (1.0 - dark / lit)) : -s;
        layer.rgba.at(x, y, 3) = static_cast<std::uint8_t>(std::lround(a * 255.0));
      } else if (s < 0) {
        layer.rgba.at(x, y, 0) = layer.rgba.at(x, y, 1) = layer.rgba.at(x, y, 2) = 0;
        layer.rgba.at(x, y, 3) = static_cast<std::uint8_t>(std::lround(-s * 255.0));
      } else {
        layer.rgba.at(x, y, 0) = layer.rgba.at(x, y, 1) = layer.rgba.at(x, y, 2) = 255;
        layer.rgba.at(x, y, 3) = static_cast<std::uint8_t>(std::lround(s * 255.0));
      }
      drawn = drawn || layer.rgba.at(x, y, 3) > 0;
    }
  if (!drawn) return {};
  return layer;
}

}  // namespace

ImageLayer draw_expression_texture(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face) {
  const FoldDepths depths = measure_fold_depths(rig.neutral, face.points);
  if (!depths.any() || rig.width <= 0 || rig.height <= 0) return {};
  // The raised lower lids are part of the skin, under its shading.
  return stack_layers(detail::draw_lid_raise(neutral_photo, rig, face, depths.eye_narrowing),
                      draw_folds(neutral_photo, rig, face, depths));
}

}  // namespace mien
