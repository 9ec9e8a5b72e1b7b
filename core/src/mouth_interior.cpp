#include "mien/mouth_interior.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mien/schema.h"
#include "mien/assert.h"
#include "mien/smooth_warp.h"
#include "bilinear_sample.h"
#include "smoothstep.h"

namespace mien {
namespace {

using Rgb = std::array<double, 3>;

// --- Proportions of the procedural interior, as fractions of the inner mouth width L
// (lip.inner.L to lip.inner.R). Chosen by eye on London faces and the astronaut; the
// teeth's are close to a real smile's (upper incisors show about an eighth of the width).
constexpr double kUpperTeethHeight = 0.12;   ///< visible upper incisors at the centre
constexpr double kTeethFillOfGap = 0.8;      ///< a narrow gap is mostly teeth, dark below
constexpr double kLowerTeethHeight = 0.055;   ///< lower incisors, when the jaw drops
constexpr double kLowerTeethFrom = 0.22;     ///< opening height (of L) where they start
constexpr double kLowerTeethFull = 0.38;     ///< ... and are fully shown
constexpr double kTongueFrom = 0.15, kTongueFull = 0.35, kTongueHeight = 0.28;  // of the gap
constexpr double kCavityFalloff = 0.08;      ///< light from the lips fades over this depth
/// The photo "shows the interior" when its opening is at least this tall somewhere
/// (fraction of L, and pixels): then its teeth are the teeth, carried by the upper lip.
constexpr double kPhotoOpening = 0.06, kPhotoOpeningPx = 3.0;
constexpr double kPhotoTeethLuma = 0.9;  ///< ... and its mean luma is this much of the skin's
/// ... and its mean colour at most this share of the lips' saturation: teeth are off-white.
constexpr double kPhotoTeethSaturation = 0.75;
/// Nothing to draw unless the opening grew by more than this (pixels) somewhere.
constexpr double kMinGrowthPx = 1.0;
/// The inner lip lines' profile from a mouth corner (x = 0) to the lip's middle point
/// (x = 1): offset = middle's offset * (1 - (1 - x)^kBowPower). Level at the middle (a
/// rounded lip, not the peak of a diamond) and as full as the bow it replaced: the
/// curve covers kBowPower / (kBowPower + 1) = 0.6 of the box over its chord.
constexpr double kBowPower = 1.5;
/// An opening this tall for its width is still a lens; from kOvalAspect on it is an oval
/// (a jaw dropped for surprise parts the lips about half as far as the mouth is wide).
constexpr double kLensAspect = 0.15, kOvalAspect = 0.5;
constexpr int kLipCurveSegments = 6;  ///< per half lip
/// Table resolution along the lip line (samples per pixel).
constexpr double kTableStep = 0.25;

// Tooth boundaries on the dental arch, as arc length from the midline in millimetres
// (mean crown widths: upper 8.5, 6.5, 7.5, 7, 7; lower 5.4, 5.9, 7, 7, 7) on a circular
// arch of radius kArchRadius whose visible part spans the mouth's half width kHalfWidth.
constexpr double kArchRadius = 26.0, kHalfWidth = 25.0;
constexpr std::array<double, 6> kUpperTeethArc = {0.0, 8.5, 15.0, 22.5, 29.5, 36.5};
constexpr std::array<double, 6> kLowerTeethArc = {0.0, 5.4, 11.3, 18.3, 25.3, 32.3};

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

/// 0 (a lens) up to kLensAspect, 1 (an oval) from kOvalAspect on, smooth between.
double opening_roundness(double aspect) { return detail::smoothstep(kLensAspect, kOvalAspect, aspect); }
using detail::sample_rgb;
using detail::smoothstep;
double luma(const Rgb& c) { return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]; }
Rgb scale(const Rgb& c, double k) { return {c[0] * k, c[1] * k, c[2] * k}; }
Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

int point(const char* name) {
  const int i = Schema::fcp30().index_of(name);
  MIEN_ASSERT(i >= 0, "the FCP30 schema names its lip points");
  return i;
}

struct LipPoints {
  int corner_l = point("mouth.L.corner"), corner_r = point("mouth.R.corner");
  int upper_l = point("lip.upper.L"), upper_mid = point("lip.upper.mid"), upper_r = point("lip.upper.R");
  int lower_l = point("lip.lower.L"), lower_mid = point("lip.lower.mid"), lower_r = point("lip.lower.R");
  int inner_l = point("lip.inner.L"), inner_upper = point("lip.inner.upper");
  int inner_r = point("lip.inner.R"), inner_lower = point("lip.inner.lower");
  int eye_l_bottom = point("eye.L.bottom"), eye_r_bottom = point("eye.R.bottom");
};

const LipPoints& lip_points() {
  static const LipPoints p;
  return p;
}


Rgb texel(const Image& image, int x, int y) {
  if (image.channels >= 3) return {double(image.at(x, y, 0)), double(image.at(x, y, 1)), double(image.at(x, y, 2))};
  const double g = image.at(x, y, 0);
  return {g, g, g};
}

/// Crossing-number test of a point against a closed polygon.
bool inside_polygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

/// Pixel centres on a grid of `step` pixels inside `polygon`, clipped to the image.
template <class Visit>
void grid_inside(const Image& image, const std::vector<Vec2>& polygon, double step, Visit&& visit) {
  double x0 = polygon[0].x, x1 = x0, y0 = polygon[0].y, y1 = y0;
  for (Vec2 p : polygon) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  for (double y = std::max(0.5, std::floor(y0) + 0.5); y < std::min(y1, image.height + 0.0); y += step)
    for (double x = std::max(0.5, std::floor(x0) + 0.5); x < std::min(x1, image.width + 0.0); x += step)
      if (inside_polygon(polygon, {x, y})) visit(static_cast<int>(x), static_cast<int>(y));
}

double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

/// The mouth's frame: origin at the opening's left end, `along` toward its right end,
/// `across` perpendicular, pointing down the face (from the upper to the lower lip).
struct MouthFrame {
  Vec2 origin{0, 0}, along{1, 0}, across{0, 1};
  double length = 0;
  explicit MouthFrame(const LipOpening& o) {
    const Vec2 d = o.upper.back() - o.upper.front();
    origin = o.upper.front();
    length = glm::length(d);
    if (length > 0) along = d / length;
    across = {-along.y, along.x};
  }
  Vec2 local(Vec2 p) const { return {glm::dot(p - origin, along), glm::dot(p - origin, across)}; }
};

/// A lip line as a function of the position along the mouth: t(s), sampled every
/// kTableStep pixel from s = 0 to the frame's length. Chains that turn back (a vertex
/// behind its predecessor) are made monotone first.
struct LineTable {
  std::vector<double> t;        ///< offset across the mouth, pixels
  std::vector<double> cosine;   ///< 1 / sqrt(1 + slope^2): vertical gap -> distance
  std::vector<Vec2> value;      ///< a per-vertex quantity interpolated like t (displacements)
};

LineTable tabulate(const MouthFrame& frame, const std::vector<Vec2>& chain, const std::vector<Vec2>* values,
                   std::size_t samples) {
  std::vector<Vec2> local;
  local.reserve(chain.size());
  double last_s = 0.0;
  for (Vec2 p : chain) {
    Vec2 q = frame.local(p);
    q.x = std::clamp(q.x, last_s, frame.length);
    last_s = q.x;
    local.push_back(q);
  }
  LineTable table;
  table.t.resize(samples);
  table.cosine.resize(samples);
  if (values) table.value.resize(samples);
  std::size_t segment = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double s = std::min(static_cast<double>(i) * kTableStep, frame.length);
    while (segment + 2 < local.size() && s > local[segment + 1].x) ++segment;
    const Vec2 a = local[segment], b = local[segment + 1];
    const double ds = b.x - a.x;
    const double f = ds > 1e-9 ? std::clamp((s - a.x) / ds, 0.0, 1.0) : 0.0;
    table.t[i] = a.y + (b.y - a.y) * f;
    const double slope = ds > 1e-9 ? (b.y - a.y) / ds : 0.0;
    table.cosine[i] = 1.0 / std::sqrt(1.0 + slope * slope);
    if (values) table.value[i] = (*values)[segment] + ((*values)[segment + 1] - (*values)[segment]) * f;
  }
  return table;
}

/// Where the boundaries between teeth fall across the mouth (u in [0, 1], 0.5 = midline),
/// for boundaries at the given arc lengths on the arch.
std::vector<double> tooth_boundaries(const std::array<double, 6>& arc) {
  std::vector<double> u;
  for (double a : arc) {
    const double angle = a / kArchRadius;
    if (angle >= std::acos(0.0)) break;
    const double x = kArchRadius * std::sin(angle) / kHalfWidth;  // of the half width
    if (x >= 1.0) break;
    u.push_back(0.5 + 0.5 * x);
    if (a > 0) u.push_back(0.5 - 0.5 * x);
  }
  std::sort(u.begin(), u.end());
  return u;
}

/// Per position along the mouth: the teeth's factors that do not depend on depth.
struct TeethTable {
  std::vector<double> arch;       ///< visible height, 1 at the midline, 0 at the corners
  std::vector<double> corridor;   ///< brightness, darker toward the corners
  std::vector<double> upper_gap;  ///< brightness, darker on a boundary between teeth
  std::vector<double> lower_gap;
  std::vector<double> upper_edge; ///< incisal edge rounding (each tooth's corners are shorter)
};

/// 1 on a tooth, down to `depth` on the boundary line, over about a pixel; and the
/// rounding of the tooth's lower corners.
void tooth_profile(const std::vector<double>& boundaries, double u, double length_px, double depth,
                   double& gap, double* edge) {
  double nearest = 1e9, left = 0.0, right = 1.0;
  for (double b : boundaries) {
    nearest = std::min(nearest, std::abs(u - b) * length_px);
    if (b <= u) left = b;
    if (b > u) { right = b; break; }
  }
  gap = 1.0 - depth * clamp01(1.0 - nearest / 0.7);
  if (edge) {
    const double w = right > left ? (u - left) / (right - left) : 0.5;  // 0..1 across the tooth
    const double c = 2.0 * w - 1.0;
    *edge = 1.0 - 0.12 * c * c * c * c;
  }
}

TeethTable tabulate_teeth(std::size_t samples, double length) {
  static const std::vector<double> upper = tooth_boundaries(kUpperTeethArc);
  static const std::vector<double> lower = tooth_boundaries(kLowerTeethArc);
  TeethTable t;
  t.arch.resize(samples);
  t.corridor.resize(samples);
  t.upper_gap.resize(samples);
  t.lower_gap.resize(samples);
  t.upper_edge.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const double u = length > 0 ? std::min(static_cast<double>(i) * kTableStep / length, 1.0) : 0.5;
    const double c = std::abs(2.0 * u - 1.0);  // 0 at the midline, 1 at a corner
    t.arch[i] = std::pow(std::max(0.0, 1.0 - c * c), 0.35);
    t.corridor[i] = 1.0 - 0.85 * smoothstep(0.5, 1.0, c);  // the buccal corridor: dark at the corners
    tooth_profile(upper, u, length, 0.2, t.upper_gap[i], &t.upper_edge[i]);
    tooth_profile(lower, u, length, 0.25, t.lower_gap[i], nullptr);
  }
  return t;
}

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }

/// HSV's saturation of a mean colour: (max - min) / max, 0 for black.
double saturation(const Rgb& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  return hi > 0.0 ? (hi - lo) / hi : 0.0;
}

}  // namespace

std::vector<Vec2> LipOpening::polygon() const {
  std::vector<Vec2> out(upper.begin(), upper.end());
  for (std::size_t i = lower.size() - 1; i-- > 1;) out.push_back(lower[i]);
  return out;
}

LipOpening inner_lip_opening(const FaceRig& rig, const Shape& points) {
  MIEN_ASSERT_EQ(points.size(), Schema::fcp30().size(), "mouth interior: an FCP30 face");
  if (rig.smooth) {  // the smooth warp draws its own curved lip lines (smooth_warp.h)
    LipOpening out;
    smooth_lip_lines(*rig.smooth, rig.neutral, points, out.upper, out.lower);
    return out;
  }
  const LipPoints& lp = lip_points();
  const Vec2 left = points[lp.inner_l], right = points[lp.inner_r];
  const double length = glm::distance(left, right);
  const Vec2 along = length > 0 ? (right - left) / length : Vec2{1, 0};
  const Vec2 across{-along.y, along.x};
  // Each lip's inner edge through its three FCPs, bowed away from the chords. Real inner
  // lip lines are curves, level where they cross the midline: a lens while the lips part
  // a little (pointed at the corners, as in a smile) and an oval once the jaw drops (a
  // surprised "O"), never the straight-sided diamond of the chords. Along each half, from
  // the end (u = 0) to the middle point (u = 1), the lens is
  //   (x, y) = (u, 1 - (1 - u)^kBowPower)      (level at the middle, 0.6 of the box)
  // and the oval the quarter ellipse (1 - cos(u pi/2), sin(u pi/2)), in units of the
  // middle point's offsets along and across the chord. The opening's roundness, 0 for
  // the lens and 1 for the oval, grows with its height over its width (opening_roundness).
  const double height = std::abs(glm::dot(points[lp.inner_upper] - points[lp.inner_lower], across));
  const double round = opening_roundness(length > 0 ? height / length : 0.0);
  auto profile = [round](double u) {
    const double q = u * std::numbers::pi / 2;
    return Vec2{(1 - round) * u + round * (1 - std::cos(q)),
                (1 - round) * (1 - std::pow(1 - u, kBowPower)) + round * std::sin(q)};
  };
  auto chain = [&](Vec2 middle) {
    const double s_mid = std::clamp(glm::dot(middle - left, along), 0.0, length);
    const double t_mid = glm::dot(middle - left, across);
    auto at = [&](double s, double t) { return left + s * along + t * across; };
    std::vector<Vec2> out;
    out.reserve(2 * kLipCurveSegments + 1);
    for (int k = 0; k < kLipCurveSegments; ++k) {
      const Vec2 f = profile(static_cast<double>(k) / kLipCurveSegments);
      out.push_back(at(f.x * s_mid, f.y * t_mid));
    }
    out.push_back(middle);
    for (int k = kLipCurveSegments - 1; k >= 0; --k) {
      const Vec2 f = profile(static_cast<double>(k) / kLipCurveSegments);
      out.push_back(at(length - f.x * (length - s_mid), f.y * t_mid));
    }
    out.front() = left;
    out.back() = right;
    return out;
  };
  return {chain(points[lp.inner_upper]), chain(points[lp.inner_lower])};
}

MouthTones sample_mouth_tones(const Image& photo, const FaceRig& rig) {
  const LipPoints& lp = lip_points();
  const Shape& neutral = rig.neutral;
  MouthTones tones;
  tones.grey = photo.channels < 3;
  const double width = glm::distance(neutral[lp.corner_l], neutral[lp.corner_r]);
  const double step = std::max(1.0, width / 48.0);

  const std::vector<Vec2> upper_lip = {neutral[lp.corner_l], neutral[lp.upper_l], neutral[lp.upper_mid],
                                       neutral[lp.upper_r], neutral[lp.corner_r], neutral[lp.inner_r],
                                       neutral[lp.inner_upper], neutral[lp.inner_l]};
  const std::vector<Vec2> lower_lip = {neutral[lp.corner_r], neutral[lp.lower_r], neutral[lp.lower_mid],
                                       neutral[lp.lower_l], neutral[lp.corner_l], neutral[lp.inner_l],
                                       neutral[lp.inner_lower], neutral[lp.inner_r]};
  Rgb sum{};
  int count = 0;
  for (const auto* lip : {&upper_lip, &lower_lip})
    grid_inside(photo, *lip, step, [&](int x, int y) {
      const Rgb c = texel(photo, x, y);
      for (int k = 0; k < 3; ++k) sum[k] += c[k];
      ++count;
    });
  tones.lips = count > 0 ? scale(sum, 1.0 / count) : Rgb{150, 90, 90};

  Rgb opening_sum{};
  int opening_count = 0;
  grid_inside(photo, inner_lip_opening(rig, neutral).polygon(), step, [&](int x, int y) {
    const Rgb c = texel(photo, x, y);
    for (int k = 0; k < 3; ++k) opening_sum[k] += c[k];
    ++opening_count;
  });
  tones.opening = opening_count > 0 ? scale(opening_sum, 1.0 / opening_count) : Rgb{};
  tones.opening_luma = luma(tones.opening);

  // Cheeks: halfway from each lower eyelid to the mouth corner below it, lateral to the
  // nose wings and above the nasolabial folds.
  std::array<std::vector<double>, 3> skin;
  const double radius = 0.12 * width;
  for (auto [eye, corner] : {std::pair{lp.eye_l_bottom, lp.corner_l}, std::pair{lp.eye_r_bottom, lp.corner_r}}) {
    const Vec2 centre = 0.5 * (neutral[eye] + neutral[corner]);
    std::vector<Vec2> square = {centre + Vec2{-radius, -radius}, centre + Vec2{radius, -radius},
                                centre + Vec2{radius, radius}, centre + Vec2{-radius, radius}};
    grid_inside(photo, square, step, [&](int x, int y) {
      const Rgb c = texel(photo, x, y);
      for (int k = 0; k < 3; ++k) skin[k].push_back(c[k]);
    });
  }
  for (int k = 0; k < 3; ++k) tones.skin[k] = skin[k].empty() ? 180.0 : median(skin[k]);

  // Teeth: an off-white a little brighter than the skin, tinted by the photo's balance.
  const double skin_luma = std::max(1.0, luma(tones.skin));
  const double teeth_luma = std::clamp(0.6 * skin_luma + 100.0, 120.0, 240.0);
  const Rgb white = {1.0, 0.95, 0.86};
  Rgb tint{};
  for (int k = 0; k < 3; ++k) tint[k] = white[k] * std::pow(std::max(1.0, tones.skin[k]) / skin_luma, 0.12);
  tones.teeth = scale(tint, teeth_luma / luma(tint));
  return tones;
}

/// The photo's opening holds teeth (not a dark gap, not lip): brighter than the skin on
/// average, and off-white. Brightness alone took the lips of London 082 and 126 for
/// teeth: dlib put their inner lip lines 0.07 and 0.18 base apart on closed mouths, over
/// lips brighter than the dark skin around them (opening 1.13 and 1.06 times the skin's
/// luma), so their smiles showed the lips' own pink carried into the opening. Their
/// openings are as saturated as the lips (1.19 and 1.07 times); the astronaut's teeth,
/// the one bundled photo that shows them, 0.61 times.
bool mouth_tones_show_teeth(const MouthTones& tones) {
  if (tones.opening_luma < kPhotoTeethLuma * luma(tones.skin)) return false;
  return tones.grey || saturation(tones.opening) <= kPhotoTeethSaturation * saturation(tones.lips);
}

ImageLayer draw_mouth_interior(const Image& photo, const FaceRig& rig, const Shape& synthesized) {
  MIEN_ASSERT(photo.empty() || (photo.width == rig.width && photo.height == rig.height),
              "mouth interior: the photo has the rig's size");
  MIEN_ASSERT(photo.empty() || (photo.channels >= 1 && photo.channels <= 4), "mouth interior: 1 to 4 channels");
  if (photo.empty() || synthesized.size() != Schema::fcp30().size() ||
      rig.neutral.size() != synthesized.size())
    return {};
  const LipOpening open = inner_lip_opening(rig, synthesized);
  const LipOpening rest = inner_lip_opening(rig, rig.neutral);
  const MouthFrame frame(open), rest_frame(rest);
  const double length = frame.length;
  if (length < 2.0 || rest_frame.length < 1.0) return {};

  // The upper lip's displacement along its inner edge (synthesized minus neutral).
  std::vector<Vec2> upper_moves;
  for (std::size_t i = 0; i < open.upper.size(); ++i) upper_moves.push_back(open.upper[i] - rest.upper[i]);

  const auto samples = static_cast<std::size_t>(std::ceil(length / kTableStep)) + 2;
  const LineTable top = tabulate(frame, open.upper, &upper_moves, samples);
  const LineTable bottom = tabulate(frame, open.lower, nullptr, samples);
  const auto rest_samples = static_cast<std::size_t>(std::ceil(rest_frame.length / kTableStep)) + 2;
  const LineTable rest_top = tabulate(rest_frame, rest.upper, nullptr, rest_samples);
  const LineTable rest_bottom = tabulate(rest_frame, rest.lower, nullptr, rest_samples);
  auto index = [](double s, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(std::lround(s / kTableStep), 0L, static_cast<long>(n) - 1));
  };

  // Did the lips part further than in the photo anywhere? And does the photo show an interior?
  double growth = 0.0, rest_height = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double h = bottom.t[i] - top.t[i];
    const std::size_t j = index(static_cast<double>(i) * kTableStep * rest_frame.length / length, rest_samples);
    const double h_rest = std::max(0.0, rest_bottom.t[j] - rest_top.t[j]);
    growth = std::max(growth, h - h_rest);
  }
  for (std::size_t j = 0; j < rest_samples; ++j) rest_height = std::max(rest_height, rest_bottom.t[j] - rest_top.t[j]);
  if (growth <= kMinGrowthPx) return {};

  const MouthTones tones = sample_mouth_tones(photo, rig);
  const bool photo_interior =
      rest_height >= std::max(kPhotoOpeningPx, kPhotoOpening * rest_frame.length) && mouth_tones_show_teeth(tones);
  const TeethTable teeth = tabulate_teeth(samples, length);
  const Rgb cavity_tint = {tones.lips[0], tones.lips[1] * 0.8, tones.lips[2] * 0.82};

  // The layer: the opening's bounding box, a pixel wider for the feather, in the image.
  const std::vector<Vec2> outline = open.polygon();
  double x0 = outline[0].x, x1 = x0, y0 = outline[0].y, y1 = y0;
  for (Vec2 p : outline) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const int left = std::max(0, static_cast<int>(std::floor(x0)) - 1);
  const int top_row = std::max(0, static_cast<int>(std::floor(y0)) - 1);
  const int right = std::min(rig.width, static_cast<int>(std::ceil(x1)) + 1);
  const int bottom_row = std::min(rig.height, static_cast<int>(std::ceil(y1)) + 1);
  if (right <= left || bottom_row <= top_row) return {};
  ImageLayer layer{Image(right - left, bottom_row - top_row, 4, 0), left, top_row};

  const double teeth_height = kUpperTeethHeight * length;
  const double lower_teeth = kLowerTeethHeight * length;
  double t_min = 0.0, t_max = 0.0;
  for (std::size_t i = 0; i < samples; ++i) t_min = std::min(t_min, top.t[i]), t_max = std::max(t_max, bottom.t[i]);

  for (int y = top_row; y < bottom_row; ++y) {
    std::uint8_t* out = layer.rgba.row(y - top_row);
    for (int x = left; x < right; ++x, out += 4) {
      const Vec2 p{x + 0.5, y + 0.5};
      const Vec2 q = frame.local(p);
      const double s = q.x, t = q.y;
      if (t < t_min - 1.0 || t > t_max + 1.0 || s < -1.0 || s > length + 1.0) continue;
      const std::size_t i = index(s, samples);
      const double upper = top.t[i], lower = bottom.t[i];
      const double signed_distance = std::min({(t - upper) * top.cosine[i], (lower - t) * bottom.cosine[i], s, length - s});
      const double alpha = clamp01(signed_distance + 0.5);
      if (alpha <= 0.0) continue;

      // The procedural interior: cavity, tongue, lower teeth, upper teeth (back to front).
      const double gap = std::max(0.0, lower - upper);
      const double from_top = t - upper, from_bottom = lower - t;
      const double u = s / length;
      const double edge = std::max(0.0, std::min(from_top, from_bottom));
      const double depth = edge / (edge + kCavityFalloff * length);
      const double centre = 1.0 - (2.0 * u - 1.0) * (2.0 * u - 1.0);
      Rgb colour = scale(cavity_tint, 0.34 - 0.2 * depth - 0.07 * centre * depth);

      const double tongue_show = smoothstep(kTongueFrom * length, kTongueFull * length, gap);
      if (tongue_show > 0.0) {
        const double c = (u - 0.5) / 0.4;
        const double tongue = kTongueHeight * gap * std::sqrt(std::max(0.0, 1.0 - c * c));
        const double cover = clamp01(tongue - from_bottom + 0.5) * tongue_show;
        const double lit = 0.3 + 0.16 * clamp01(1.0 - (tongue - from_bottom) / std::max(1.0, tongue));
        colour = mix(colour, scale(tones.lips, 0.55 - lit * 0.4), cover);
      }
      const double lower_show = smoothstep(kLowerTeethFrom * length, kLowerTeethFull * length, gap);
      if (lower_show > 0.0) {
        const double height = std::min(lower_teeth, 0.25 * gap) * teeth.arch[i] * lower_show;
        const double cover = clamp01(height - from_bottom + 0.5) * (height > 0.3 ? 1.0 : 0.0);
        colour = mix(colour, scale(tones.teeth, 0.62 * teeth.corridor[i] * teeth.lower_gap[i]), cover);
      }
      if (!photo_interior) {
        const double height = std::min(teeth_height * teeth.arch[i], kTeethFillOfGap * gap) * teeth.upper_edge[i];
        const double cover = clamp01(height - from_top + 0.5);
        const double lip_shadow = 0.8 + 0.2 * smoothstep(0.0, 2.0, from_top);
        Rgb tooth = scale(tones.teeth, teeth.corridor[i] * teeth.upper_gap[i] * lip_shadow);
        // The incisal edge is thinner enamel: a little darker and cooler than the crown.
        const double tip = 0.5 * smoothstep(0.65 * height, height, from_top);
        tooth = mix(tooth, {tooth[0] * 0.82, tooth[1] * 0.85, tooth[2] * 0.9}, tip);
        colour = mix(colour, tooth, cover);
      } else {
        // The photo's own interior, carried by the upper lip, where it falls inside the
        // neutral opening (half a pixel short of its lower lip, which is not interior).
        const Vec2 source = p - top.value[i];
        const Vec2 r = rest_frame.local(source);
        if (r.x >= 0.0 && r.x <= rest_frame.length) {
          const std::size_t j = index(r.x, rest_samples);
          const double inside = std::min(r.y - rest_top.t[j] + 1.0, rest_bottom.t[j] - 0.5 - r.y);
          const double weight = clamp01(inside + 0.5);
          if (weight > 0.0) colour = mix(colour, sample_rgb(photo, source), weight);
        }
      }
      if (tones.grey) colour[0] = colour[1] = colour[2] = luma(colour);
      out[0] = to_byte(colour[0]);
      out[1] = to_byte(colour[1]);
      out[2] = to_byte(colour[2]);
      out[3] = to_byte(alpha * 255.0);
    }
  }
  return layer;
}

}  // namespace mien
