#include "mien/eye_interior.h"

#include <algorithm>
#include <cmath>

#include "mien/face_frame.h"
#include "mien/schema.h"
#include "bilinear_sample.h"
#include "smoothstep.h"

namespace mien {
namespace {

// Helpers here are named for this file: a unity build puts mouth_interior.cpp's
// sample/luma/mix in the same scope.
using EyeRgb = std::array<double, 3>;
using detail::sample_rgb;

// --- Proportions, in base units (inner eye corner to inner eye corner) unless said.
// Chosen by eye on London faces (base about 62 px) and the bundled faces.
/// The layer starts this far below the warped upper lid curve, which is fitted to the lash
/// line's lower edge (fit_upper_lid): its soft edge then ends inside the lashes, which stay
/// the photo's. (Before the fit the FCP curve ran 1-3 px under London lash lines and the
/// layer had to reach 0.012 base above it.)
constexpr double kLashInset = 0.0;
constexpr double kLowerInset = 0.006;   ///< ... and ends this far above the warped lower lid line
constexpr double kFeather = 0.016;      ///< width of its soft edge (at least a pixel)
/// The neutral photo's band just under its upper lid curve (lash shadow, the lid's own
/// margin, and the lash line itself where a lid runs lower than the curve) is no eyeball
/// once the lid has gone up: the fill replaces it, blended over kFillBlend. Replacing
/// real eyeball there costs little: the fill is the same sclera colour and iris rings.
constexpr double kNeutralLidBand = 0.045, kFillBlend = 0.02;
/// A pixel of the neutral iris this much brighter (luma) than the fill's is a catchlight.
constexpr double kCatchlight = 40.0;
/// The raised lid and its lashes shade the eyeball under them.
constexpr double kLidShadow = 0.5, kLidShadowWidth = 0.1;
/// A detected iris radius is kept within these shares of the eye's corner-to-corner
/// length (London faces: 0.21-0.25; a typical one where none is found).
constexpr double kIrisRadiusMin = 0.17, kIrisRadiusMax = 0.27, kIrisRadiusTypical = 0.22;
/// Contrast (grey levels) between the iris and the sclera below which no iris is found.
constexpr double kIrisContrast = 12.0;
constexpr int kLidSamples = 24;      ///< segments of each lid curve carried through the warp
constexpr int kTableSamples = 96;    ///< samples of a lid line along the eye
constexpr int kScleraBins = 20;      ///< the sclera colour profile along the eye

double eye_luma(const EyeRgb& c) { return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]; }

EyeRgb eye_mix(const EyeRgb& a, const EyeRgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}


/// A lid as the FCPs give it: through both corners (v = 0 at u = 0 and 1) and the lid
/// point (peak_u, peak_v), peak_v * (1 - |t|^power) on each side of it (t: 0 at the lid
/// point, 1 at a corner), meeting there with zero slope. The lower lid is a parabola
/// (power 2); the upper lid arches rounder, as real upper lids do (a parabola runs 2-4 px
/// under London faces' lash lines near the corners), and is then fitted to the photo.
constexpr double kUpperLidPower = 2.5;
double lid_curve(double u, double peak_u, double peak_v, double power) {
  u = std::clamp(u, 0.0, 1.0);
  const double t = u < peak_u ? (peak_u - u) / peak_u : (u - peak_u) / (1.0 - peak_u);
  return peak_v * (1.0 - std::pow(t, power));
}

/// An eye in its own frame: u from the outer (0) to the inner corner (1), v across in
/// pixels, positive down the face. Two frames of one eye differ by a similarity, which
/// is how the eyeball (fixed to the skull, like the corners) moves.
struct EyeLidFrame {
  Vec2 origin{0, 0}, along{1, 0}, down{0, 1};
  double length = 0;
  double top_u = 0.5, top_v = 0, bottom_u = 0.5, bottom_v = 0;
  EyeLidFrame(const Shape& s, const EyeLandmarks& e) {
    origin = s[static_cast<std::size_t>(e.outer)];
    const Vec2 d = s[static_cast<std::size_t>(e.inner)] - origin;
    length = glm::length(d);
    if (length > 0) along = d / length;
    down = {-along.y, along.x};
    if (down.y < 0) down = -down;
    const Vec2 t = local(s[static_cast<std::size_t>(e.top)]), b = local(s[static_cast<std::size_t>(e.bottom)]);
    top_u = std::clamp(t.x, 0.2, 0.8), top_v = t.y;
    bottom_u = std::clamp(b.x, 0.2, 0.8), bottom_v = b.y;
  }
  Vec2 local(Vec2 p) const { return {glm::dot(p - origin, along) / std::max(length, 1e-9), glm::dot(p - origin, down)}; }
  Vec2 at(double u, double v) const { return origin + u * length * along + v * down; }
  /// The upper lid as fitted to the photo's lash line (fit_upper_lid): pixels added to
  /// the curve through the FCPs, a symmetric and a lopsided bump that vanish at the corners.
  double lid_bump = 0, lid_tilt = 0;
  double upper(double u) const {
    const double c = std::clamp(u, 0.0, 1.0), bump = 4.0 * c * (1.0 - c);
    return lid_curve(u, top_u, top_v, kUpperLidPower) + lid_bump * bump + lid_tilt * bump * (2.0 * c - 1.0);
  }
  double lower(double u) const { return lid_curve(u, bottom_u, bottom_v, 2.0); }
};

/// Fits the frame's upper lid to the neutral photo's lash line: at u = 0.1 ... 0.9 the
/// darkest row within 0.08 base above to 0.04 base below the FCP curve is the lash line,
/// its lower edge half a lash line (0.015 base) below; a least-squares fit of the two
/// bumps to those edges, each weighted by how much brighter the eyeball under it is (a
/// clear edge over sclera counts, an edge over a dark iris little), bounded to 0.05 base.
void fit_upper_lid(const Image& photo, EyeLidFrame& f, double base) {
  if (photo.empty() || f.length < 6) return;
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (int k = 1; k <= 9; ++k) {
    const double u = k / 10.0, c = f.upper(u);
    const auto row_luma = [&](double v) {
      const double du = 1.0 / f.length;
      return (eye_luma(sample_rgb(photo, f.at(u - du, v))) + eye_luma(sample_rgb(photo, f.at(u, v))) +
              eye_luma(sample_rgb(photo, f.at(u + du, v)))) / 3.0;
    };
    double darkest = 1e9, at = c;
    for (double v = c - 0.08 * base; v <= c + 0.04 * base; v += 0.5) {
      const double l = row_luma(v);
      if (l < darkest) darkest = l, at = v;
    }
    const double weight = std::max(0.0, row_luma(at + 0.06 * base) - darkest);
    const double offset = at + 0.015 * base - c;
    const double b1 = 4.0 * u * (1.0 - u), b2 = b1 * (2.0 * u - 1.0);
    s11 += weight * b1 * b1, s12 += weight * b1 * b2, s22 += weight * b2 * b2;
    r1 += weight * b1 * offset, r2 += weight * b2 * offset;
  }
  const double det = s11 * s22 - s12 * s12;
  if (s11 <= 1e-9) return;
  double bump = r1 / s11, tilt = 0.0;
  if (std::abs(det) > 1e-9 * s11 * s22) bump = (r1 * s22 - r2 * s12) / det, tilt = (s11 * r2 - s12 * r1) / det;
  f.lid_bump = std::clamp(bump, -0.05 * base, 0.05 * base);
  f.lid_tilt = std::clamp(tilt, -0.05 * base, 0.05 * base);
}

/// The neutral eye's frame with its upper lid fitted to the photo.
EyeLidFrame neutral_eye_frame(const Image& photo, const Shape& neutral, int eye) {
  EyeLidFrame f(neutral, kEyeLandmarks[static_cast<std::size_t>(eye)]);
  fit_upper_lid(photo, f, FaceFrame::of(neutral).base);
  return f;
}

/// Where the warp takes neutral point `p`: the affine map of the mesh triangle holding it.
Vec2 eye_warped_point(const Mesh& mesh, const std::vector<Vec2>& moved, Vec2 p) {
  if (moved.size() != mesh.vertices.size()) return p;
  for (const Triangle& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[static_cast<std::size_t>(t[0])], b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec2 c = mesh.vertices[static_cast<std::size_t>(t[2])];
    if (p.x < std::min({a.x, b.x, c.x}) - 1e-9 || p.x > std::max({a.x, b.x, c.x}) + 1e-9 ||
        p.y < std::min({a.y, b.y, c.y}) - 1e-9 || p.y > std::max({a.y, b.y, c.y}) + 1e-9)
      continue;
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12) continue;
    const double wb = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / area;
    const double wc = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
    const double wa = 1.0 - wb - wc;
    if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
    return wa * moved[static_cast<std::size_t>(t[0])] + wb * moved[static_cast<std::size_t>(t[1])] +
           wc * moved[static_cast<std::size_t>(t[2])];
  }
  return p;
}

/// A lid line as v(u) in an eye frame, on kTableSamples + 1 samples from u = 0 to 1.
/// A chain that turns back along the eye is made monotone first.
std::vector<double> tabulate_lid(const EyeLidFrame& frame, const std::vector<Vec2>& chain) {
  std::vector<Vec2> local;
  double last_u = 0.0;
  for (Vec2 p : chain) {
    Vec2 q = frame.local(p);
    q.x = std::clamp(q.x, last_u, 1.0);
    last_u = q.x;
    local.push_back(q);
  }
  std::vector<double> v(kTableSamples + 1);
  std::size_t seg = 0;
  for (int i = 0; i <= kTableSamples; ++i) {
    const double u = static_cast<double>(i) / kTableSamples;
    while (seg + 2 < local.size() && u > local[seg + 1].x) ++seg;
    const Vec2 a = local[seg], b = local[seg + 1];
    const double f = b.x - a.x > 1e-12 ? std::clamp((u - a.x) / (b.x - a.x), 0.0, 1.0) : 0.0;
    v[static_cast<std::size_t>(i)] = a.y + (b.y - a.y) * f;
  }
  return v;
}

double table_at(const std::vector<double>& table, double u) {
  const double f = std::clamp(u, 0.0, 1.0) * kTableSamples;
  const int i = std::min(static_cast<int>(f), kTableSamples - 1);
  const double t = f - i;
  return table[static_cast<std::size_t>(i)] * (1 - t) + table[static_cast<std::size_t>(i) + 1] * t;
}

/// The sclera's colour along the eye (kScleraBins bins over u), from the neutral photo:
/// per bin the mean of the 40-80% brightest pixels in the middle of the opening clear
/// of the iris (so lashes, the lids' shadow and a catchlight count for little); bins with
/// none (the iris fills them) interpolated from their neighbours, then smoothed.
std::array<EyeRgb, kScleraBins> sclera_profile(const Image& photo, const EyeLidFrame& rest, const IrisEstimate& iris) {
  std::array<std::vector<EyeRgb>, kScleraBins> bins;
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (int i = 0; i <= 8; ++i)
    for (const double v : {rest.upper(i / 8.0), rest.lower(i / 8.0)}) {
      const Vec2 p = rest.at(i / 8.0, v);
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  for (int y = std::max(0, int(std::floor(y0))); y < std::min(photo.height, int(std::ceil(y1)) + 1); ++y)
    for (int x = std::max(0, int(std::floor(x0))); x < std::min(photo.width, int(std::ceil(x1)) + 1); ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      const Vec2 q = rest.local(p);
      if (q.x <= 0.03 || q.x >= 0.97) continue;
      const double a = rest.upper(q.x), b = rest.lower(q.x), open = b - a;
      if (open < 1.5 || q.y < a + 0.25 * open || q.y > b - 0.2 * open) continue;
      if (glm::distance(p, iris.centre) < 1.15 * iris.radius + 1.0) continue;  // clear of the limbus
      bins[static_cast<std::size_t>(std::min(kScleraBins - 1, int(q.x * kScleraBins)))].push_back(sample_rgb(photo, p));
    }
  std::array<EyeRgb, kScleraBins> colour{};
  std::array<bool, kScleraBins> valid{};
  for (int k = 0; k < kScleraBins; ++k) {
    auto& b = bins[static_cast<std::size_t>(k)];
    if (b.size() < 2) continue;
    std::sort(b.begin(), b.end(), [](const EyeRgb& l, const EyeRgb& r) { return eye_luma(l) < eye_luma(r); });
    const std::size_t from = b.size() * 2 / 5, to = std::max(from + 1, b.size() * 4 / 5);
    EyeRgb sum{};
    for (std::size_t i = from; i < to; ++i)
      for (int c = 0; c < 3; ++c) sum[static_cast<std::size_t>(c)] += b[i][static_cast<std::size_t>(c)] / double(to - from);
    colour[static_cast<std::size_t>(k)] = sum;
    valid[static_cast<std::size_t>(k)] = true;
  }
  // A light grey where the photo shows no sclera at all (an eye the iris fills).
  if (std::none_of(valid.begin(), valid.end(), [](bool v) { return v; })) {
    colour.fill({190.0, 186.0, 182.0});
    return colour;
  }
  for (int k = 0; k < kScleraBins; ++k) {
    if (valid[static_cast<std::size_t>(k)]) continue;
    int l = k - 1, r = k + 1;
    while (l >= 0 && !valid[static_cast<std::size_t>(l)]) --l;
    while (r < kScleraBins && !valid[static_cast<std::size_t>(r)]) ++r;
    if (l < 0) colour[static_cast<std::size_t>(k)] = colour[static_cast<std::size_t>(r)];
    else if (r >= kScleraBins) colour[static_cast<std::size_t>(k)] = colour[static_cast<std::size_t>(l)];
    else colour[static_cast<std::size_t>(k)] = eye_mix(colour[static_cast<std::size_t>(l)], colour[static_cast<std::size_t>(r)], double(k - l) / (r - l));
  }
  // Interpolation fills only invalid bins, reading valid ones: the order above is safe.
  std::array<EyeRgb, kScleraBins> smooth = colour;
  for (int k = 0; k < kScleraBins; ++k) {
    const EyeRgb& l = colour[static_cast<std::size_t>(std::max(0, k - 1))];
    const EyeRgb& r = colour[static_cast<std::size_t>(std::min(kScleraBins - 1, k + 1))];
    for (int c = 0; c < 3; ++c)
      smooth[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)] =
          0.25 * l[static_cast<std::size_t>(c)] + 0.5 * colour[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)] +
          0.25 * r[static_cast<std::size_t>(c)];
  }
  return smooth;
}

EyeRgb sclera_at(const std::array<EyeRgb, kScleraBins>& profile, double u) {
  const double f = std::clamp(u * kScleraBins - 0.5, 0.0, kScleraBins - 1.0);
  const int i = std::min(static_cast<int>(f), kScleraBins - 2);
  return eye_mix(profile[static_cast<std::size_t>(i)], profile[static_cast<std::size_t>(i) + 1], f - i);
}

/// The colour of the iris where the neutral lids hid it, at rest-frame point (u, v): the
/// photo's iris at the same radius from its centre (irises are rings: limbus, stroma,
/// pupil), at the nearest angle toward the horizontal that the photo shows, below the
/// upper lid's band `upper_margin` and above the lower lid by `lower_margin` (pixels).
/// A radius no row shows is taken from the mirror image below the centre.
EyeRgb hidden_iris(const Image& photo, const EyeLidFrame& rest, Vec2 centre, double u, double v, double upper_margin,
                   double lower_margin) {
  const double dx = (u - centre.x) * rest.length, dy = v - centre.y;
  const double radius = std::sqrt(dx * dx + dy * dy), side = dx < 0 ? -1.0 : 1.0;
  const auto visible = [&](double cu, double cv) {
    return cu > 0.0 && cu < 1.0 && cv > rest.upper(cu) + upper_margin && cv < rest.lower(cu) - lower_margin;
  };
  for (int k = 0; k <= 32; ++k) {
    const double ky = dy * (1.0 - k / 32.0);
    const double kx = side * std::sqrt(std::max(0.0, radius * radius - ky * ky));
    const double cu = centre.x + kx / std::max(rest.length, 1e-9), cv = centre.y + ky;
    if (visible(cu, cv)) return sample_rgb(photo, rest.at(cu, cv));
  }
  const double lo = rest.upper(u) + upper_margin, hi = rest.lower(u) - lower_margin;
  return sample_rgb(photo, rest.at(u, lo < hi ? std::clamp(2.0 * centre.y - v, lo, hi) : 0.5 * (lo + hi)));
}

std::uint8_t eye_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }

}  // namespace

IrisEstimate find_iris(const Image& photo, const Shape& neutral, int eye) {
  const EyeLidFrame f = neutral_eye_frame(photo, neutral, eye);
  IrisEstimate typical;
  typical.centre = f.at(0.5, 0.5 * (f.upper(0.5) + f.lower(0.5)));
  typical.radius = kIrisRadiusTypical * f.length;
  if (f.length < 6 || photo.empty()) return typical;
  const auto column_luma = [&](double u, double from, double to) {
    const double a = f.upper(u), b = f.lower(u), open = b - a;
    const int n = std::max(3, static_cast<int>((to - from) * open / 0.5));
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += eye_luma(sample_rgb(photo, f.at(u, a + open * (from + (to - from) * (k + 0.5) / n))));
    return sum / n;
  };
  // The mean luma of each column across the middle of the opening, 0.1 to 0.9 along.
  const int n = std::max(16, static_cast<int>(2 * f.length));
  std::vector<double> u(static_cast<std::size_t>(n)), profile(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    u[static_cast<std::size_t>(i)] = 0.1 + 0.8 * (i + 0.5) / n;
    const double ui = u[static_cast<std::size_t>(i)];
    profile[static_cast<std::size_t>(i)] = f.lower(ui) - f.upper(ui) < 2.0 ? 1e9 : column_luma(ui, 0.3, 0.7);
  }
  std::vector<double> smooth = profile;
  for (int i = 1; i + 1 < n; ++i)
    if (profile[static_cast<std::size_t>(i - 1)] < 1e8 && profile[static_cast<std::size_t>(i + 1)] < 1e8)
      smooth[static_cast<std::size_t>(i)] = (profile[static_cast<std::size_t>(i - 1)] + 2 * profile[static_cast<std::size_t>(i)] +
                                             profile[static_cast<std::size_t>(i + 1)]) / 4;
  std::vector<double> values;
  for (double v : smooth)
    if (v < 1e8) values.push_back(v);
  if (values.size() < 8) return typical;
  const auto darkest = std::min_element(smooth.begin(), smooth.end());
  const int m = static_cast<int>(darkest - smooth.begin());
  std::sort(values.begin(), values.end());
  const double bright = values[values.size() * 85 / 100];
  if (bright - *darkest < kIrisContrast) return typical;
  // Closer to the sclera than to the pupil: a light (blue, grey) iris is nearer the
  // sclera's luma than the pupil's, and its limbus is the edge that counts.
  const double threshold = bright - 0.42 * (bright - *darkest);
  // The dark run around the darkest column, its ends interpolated to the threshold.
  const auto s = [&](int i) { return smooth[static_cast<std::size_t>(i)]; };
  int a = m, b = m;
  while (a > 0 && s(a - 1) < threshold) --a;
  while (b + 1 < n && s(b + 1) < threshold) ++b;
  const double step = 0.8 / n;
  double ua = u[static_cast<std::size_t>(a)], ub = u[static_cast<std::size_t>(b)];
  if (a > 0) ua -= step * (threshold - s(a)) / std::max(1e-9, s(a - 1) - s(a));
  if (b + 1 < n) ub += step * (threshold - s(b)) / std::max(1e-9, s(b + 1) - s(b));
  // The limbus is the steepest rise on each side of the darkest column, 0.12-0.34 of the
  // eye's length from it: a shadowed sclera or a corner's lashes can stay under any
  // threshold and run the dark run into the corner (London 013). The run's end is kept
  // where no rise beats kIrisContrast over 2 px.
  const int k = std::max(1, static_cast<int>(std::lround(n / (0.8 * f.length))));  // samples per pixel
  const auto limbus = [&](int dir, double fallback) {
    double best = kIrisContrast, at = fallback;
    for (int i = m + dir * static_cast<int>(0.12 / step); i - k >= 0 && i + k < n && std::abs(i - m) * step <= 0.34; i += dir) {
      if (s(i - k) > 1e8 || s(i + k) > 1e8) continue;
      const double rise = dir * (s(i + k) - s(i - k));
      if (rise > best) best = rise, at = u[static_cast<std::size_t>(i)];
    }
    return at;
  };
  ua = limbus(-1, ua);
  ub = limbus(1, ub);
  IrisEstimate iris;
  iris.found = true;
  iris.radius = std::clamp(0.5 * (ub - ua) * f.length, kIrisRadiusMin * f.length, kIrisRadiusMax * f.length);
  const double uc = 0.5 * (ua + ub);
  // The lower edge in the centre column: the first bright pixel below the middle, or the
  // lower lid where it covers the iris; the centre is a radius above it.
  const double top = f.upper(uc), bottom = f.lower(uc), open = bottom - top;
  double edge = bottom;
  for (double v = top + 0.5 * open; v < bottom; v += 0.5)
    if (eye_luma(sample_rgb(photo, f.at(uc, v))) > threshold) {
      edge = v;
      break;
    }
  // An iris that runs into the lower lid is hidden by both lids: by about a third of
  // the hidden height at the bottom (a lower lid covers 0-1 mm, an upper 1-2 mm).
  const double hidden = std::max(0.0, 2.0 * iris.radius - open);
  if (edge >= bottom) edge = bottom + hidden / 3.0;
  const double low = top + 0.2 * open, high = bottom - 0.3 * iris.radius;
  const double vc = std::clamp(edge - iris.radius, std::min(low, high), high);
  iris.centre = f.at(uc, vc);
  return iris;
}

std::array<double, 2> eye_opening_growth(const Shape& neutral, const Shape& synthesized) {
  if (neutral.size() != Schema::fcp30().size() || synthesized.size() != neutral.size()) return {0.0, 0.0};
  const Shape n = FaceFrame::of(neutral).to_normalized(neutral), s = FaceFrame::of(synthesized).to_normalized(synthesized);
  std::array<double, 2> growth{};
  for (std::size_t e = 0; e < 2; ++e) {
    const auto top = static_cast<std::size_t>(kEyeLandmarks[e].top), bottom = static_cast<std::size_t>(kEyeLandmarks[e].bottom);
    growth[e] = (s[top].y - s[bottom].y) - (n[top].y - n[bottom].y);
  }
  return growth;
}

EyeAperture warped_eye_aperture(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face, int eye) {
  const EyeLidFrame rest = neutral_eye_frame(neutral_photo, rig.neutral, eye);
  EyeAperture out;
  for (int i = 0; i <= kLidSamples; ++i) {
    const double u = static_cast<double>(i) / kLidSamples;
    out.upper.push_back(eye_warped_point(rig.mesh, face.moved, rest.at(u, rest.upper(u))));
    out.lower.push_back(eye_warped_point(rig.mesh, face.moved, rest.at(u, rest.lower(u))));
  }
  return out;
}

ImageLayer draw_eye_interior(const Image& photo, const FaceRig& rig, const SynthesizedFace& face) {
  if (photo.empty() || photo.width != rig.width || photo.height != rig.height ||
      rig.neutral.size() != Schema::fcp30().size() || face.points.size() != rig.neutral.size())
    return {};
  const std::array<double, 2> growth = eye_opening_growth(rig.neutral, face.points);
  if (growth[0] <= 0 && growth[1] <= 0) return {};
  const double base = FaceFrame::of(rig.neutral).base;
  const double feather = std::max(1.0, kFeather * base);

  struct EyePlan {
    int eye;
    double fade;
    EyeAperture aperture;
  };
  std::vector<EyePlan> plans;
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (int e = 0; e < 2; ++e) {
    const double fade = detail::smoothstep(0.0, kEyeGrowthRamp, growth[static_cast<std::size_t>(e)]);
    if (fade <= 0) continue;
    EyePlan plan{e, fade, warped_eye_aperture(photo, rig, face, e)};
    for (const auto* chain : {&plan.aperture.upper, &plan.aperture.lower})
      for (Vec2 p : *chain) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    plans.push_back(std::move(plan));
  }
  if (plans.empty()) return {};
  const int left = std::max(0, static_cast<int>(std::floor(x0)) - 1), top = std::max(0, static_cast<int>(std::floor(y0)) - 1);
  const int right = std::min(rig.width, static_cast<int>(std::ceil(x1)) + 1);
  const int bottom = std::min(rig.height, static_cast<int>(std::ceil(y1)) + 1);
  if (right <= left || bottom <= top) return {};
  ImageLayer layer{Image(right - left, bottom - top, 4, 0), left, top};
  const bool grey = photo.channels < 3;
  bool drawn = false;

  for (const EyePlan& plan : plans) {
    const EyeLandmarks& marks = kEyeLandmarks[static_cast<std::size_t>(plan.eye)];
    const EyeLidFrame rest = neutral_eye_frame(photo, rig.neutral, plan.eye), now(face.points, marks);
    if (rest.length < 4 || now.length < 4) continue;
    const double scale = rest.length / now.length;  // now pixels -> neutral pixels
    const std::vector<double> upper = tabulate_lid(now, plan.aperture.upper);
    const std::vector<double> lower = tabulate_lid(now, plan.aperture.lower);
    const IrisEstimate iris = find_iris(photo, rig.neutral, plan.eye);
    const Vec2 iris_local = rest.local(iris.centre);
    const std::array<EyeRgb, kScleraBins> sclera = sclera_profile(photo, rest, iris);
    double ex0 = 1e18, ey0 = 1e18, ex1 = -1e18, ey1 = -1e18;
    for (const auto* chain : {&plan.aperture.upper, &plan.aperture.lower})
      for (Vec2 p : *chain) ex0 = std::min(ex0, p.x), ex1 = std::max(ex1, p.x), ey0 = std::min(ey0, p.y), ey1 = std::max(ey1, p.y);
    for (int y = std::max(top, int(std::floor(ey0)) - 1); y < std::min(bottom, int(std::ceil(ey1)) + 1); ++y)
      for (int x = std::max(left, int(std::floor(ex0)) - 1); x < std::min(right, int(std::ceil(ex1)) + 1); ++x) {
        const Vec2 q = now.local(Vec2{x + 0.5, y + 0.5});
        const double u = q.x, v = q.y;
        if (u <= 0.0 || u >= 1.0) continue;
        const double lid_top = table_at(upper, u), lid_bottom = table_at(lower, u);
        const double inside = std::min(v - (lid_top + kLashInset * base), (lid_bottom - kLowerInset * base) - v);
        const double alpha = std::clamp(inside / feather + 0.5, 0.0, 1.0) * plan.fade;
        if (alpha <= 0.0) continue;
        // The neutral eyeball where this pixel is in the eye's own (similarity) frame.
        const double vr = v * scale;
        const Vec2 source = rest.at(u, vr);
        const double ru = rest.upper(u), rl = rest.lower(u);
        const double fill = std::max(
            1.0 - detail::smoothstep(ru + (kNeutralLidBand - kFillBlend) * base, ru + (kNeutralLidBand + kFillBlend) * base, vr),
            detail::smoothstep(rl + 0.5, rl + 1.5, vr));
        EyeRgb colour = sample_rgb(photo, source);
        if (fill > 0.0) {
          // Uncovered eyeball: the iris's circle continued, its rings from the part the
          // photo shows (hidden_iris); sclera around it.
          EyeRgb ball = sclera_at(sclera, u);
          const double d = glm::distance(source, iris.centre);
          const double in_iris = 1.0 - detail::smoothstep(iris.radius - 0.7, iris.radius + 0.7, d);
          if (in_iris > 0.0) {
            EyeRgb iris_colour = hidden_iris(photo, rest, iris_local, u, vr, (kNeutralLidBand + kFillBlend) * base, 0.02 * base);
            // A catchlight is the light's reflection on the cornea: it stays where the photo
            // has it, under the neutral lid line as much as over the continued iris.
            if (vr > ru && eye_luma(colour) > eye_luma(iris_colour) + kCatchlight) iris_colour = colour;
            ball = eye_mix(ball, iris_colour, in_iris);
          }
          const double below_lid = (v - lid_top) * scale / base;
          const double lit = std::clamp(below_lid / kLidShadowWidth, 0.0, 1.0);
          const double shade = 1.0 - kLidShadow * (1.0 - lit) * (1.0 - lit);
          for (double& c : ball) c *= shade;
          colour = eye_mix(colour, ball, fill);
        }
        if (grey) colour[0] = colour[1] = colour[2] = eye_luma(colour);
        std::uint8_t* out = layer.rgba.row(y - top) + 4 * (x - left);
        for (int c = 0; c < 3; ++c) out[c] = eye_byte(colour[static_cast<std::size_t>(c)]);
        out[3] = eye_byte(alpha * 255.0);
        drawn = true;
      }
  }
  if (!drawn) return {};
  return layer;
}

}  // namespace mien
