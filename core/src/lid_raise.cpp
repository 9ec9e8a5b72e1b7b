#include "lid_raise.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/face_frame.h"
#include "mien/schema.h"
#include "bilinear_sample.h"
#include "smoothstep.h"

namespace mien::detail {

namespace {

// FCP30 eyes (docs/fcp30.md): outer, top, inner, bottom corners of each eye.
struct EyePoints {
  int outer, top, inner, bottom;
};
constexpr std::array<EyePoints, 2> kEyes = {EyePoints{10, 11, 12, 13}, EyePoints{16, 15, 14, 17}};

/// At a full smile the lower lid's middle rises this far (base units): about a quarter
/// of an open eye's height (0.28 base on the London faces).
constexpr double kFullRaise = 0.07;

/// An eye in its own frame: u from the outer (0) to the inner corner (1), v across in
/// pixels, positive toward the cheek; each lid a parabola through its FCP.
struct EyeFrame {
  Vec2 origin{0, 0}, along{1, 0}, down{0, 1};
  double length = 0;
  double lower_u = 0.5, lower_v = 0, upper_u = 0.5, upper_v = 0;
  EyeFrame(const Shape& s, const EyePoints& e) {
    origin = s[e.outer];
    const Vec2 d = s[e.inner] - origin;
    length = glm::length(d);
    if (length > 0) along = d / length;
    down = {-along.y, along.x};
    if (down.y < 0) down = -down;
    const auto local = [&](Vec2 p) { return Vec2{glm::dot(p - origin, along) / std::max(length, 1e-9), glm::dot(p - origin, down)}; };
    const Vec2 b = local(s[e.bottom]), t = local(s[e.top]);
    lower_u = std::clamp(b.x, 0.1, 0.9), lower_v = b.y;
    upper_u = std::clamp(t.x, 0.1, 0.9), upper_v = t.y;
  }
  double lower(double u) const { return lower_v * u * (1 - u) / (lower_u * (1 - lower_u)); }
  double upper(double u) const { return upper_v * u * (1 - u) / (upper_u * (1 - upper_u)); }
  Vec2 at(double u, double v) const { return origin + u * length * along + v * down; }
  Vec2 local(Vec2 p) const { return {glm::dot(p - origin, along) / std::max(length, 1e-9), glm::dot(p - origin, down)}; }
};


}  // namespace

double lid_raise_amount(double smile, double lid_rise) {
  return std::max(0.0, kFullRaise * std::clamp(smile, 0.0, 1.0) - std::max(0.0, lid_rise));
}

ImageLayer draw_lid_raise(const Image& photo, const FaceRig& rig, const SynthesizedFace& face, double amount) {
  if (amount <= 0 || photo.empty() || photo.width != rig.width || photo.height != rig.height ||
      face.points.size() != Schema::fcp30().size() || rig.neutral.size() != face.points.size())
    return {};
  const double base = FaceFrame::of(face.points).base;
  const double raise_px = amount * base;
  // Below the lid the shift fades over this band, so the moved lid meets the warp.
  const double band = std::max(0.12 * base, 2.0 * raise_px);

  // One box around both eyes' lower halves.
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const EyePoints& e : kEyes)
    for (int i : {e.outer, e.inner, e.bottom, e.top}) {
      const Vec2 p = face.points[static_cast<std::size_t>(i)];
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y + band + 2);
    }
  const int left = std::max(0, static_cast<int>(std::floor(x0)) - 1), top = std::max(0, static_cast<int>(std::floor(y0)) - 1);
  const int right = std::min(rig.width, static_cast<int>(std::ceil(x1)) + 2);
  const int bottom = std::min(rig.height, static_cast<int>(std::ceil(y1)) + 2);
  if (right <= left || bottom <= top) return {};
  ImageLayer layer{Image(right - left, bottom - top, 4, 0), left, top};
  bool drawn = false;
  for (const EyePoints& e : kEyes) {
    const EyeFrame now(face.points, e), rest(rig.neutral, e);
    if (now.length < 4 || rest.length < 4) continue;
    const double scale = rest.length / now.length;
    for (int y = top; y < bottom; ++y)
      for (int x = left; x < right; ++x) {
        const Vec2 q = now.local(Vec2{x + 0.5, y + 0.5});
        const double u = q.x, v = q.y;
        if (u <= 0.02 || u >= 0.98) continue;
        const double lid = now.lower(u);
        const double opening = lid - now.upper(u);
        const double r = std::min(raise_px * std::pow(4 * u * (1 - u), 0.8), 0.45 * std::max(0.0, opening));
        if (r < 0.25) continue;
        const double edge = lid - r;
        if (v < edge - 1 || v > lid + band) continue;
        // The lid's skin moved up by r at and above the old lid line, less and less
        // below it: the pixel shows the neutral photo at v + shift.
        const double shift = r * (1 - smoothstep(lid, lid + band, v));
        const double from_lid = (v + shift - lid) * scale;  // below the neutral lid line, pixels
        const Vec2 src = rest.at(u, rest.lower(u) + from_lid);
        const double alpha = std::clamp(v - edge + 0.5, 0.0, 1.0) * (1 - smoothstep(lid + 0.5 * band, lid + band, v));
        if (alpha <= 0) continue;
        const std::array<double, 3> c = sample_rgb(photo, src);
        std::uint8_t* out = layer.rgba.row(y - top) + 4 * (x - left);
        const double a = std::max(alpha, out[3] / 255.0);
        for (int k = 0; k < 3; ++k)
          out[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[static_cast<std::size_t>(k)], 0.0, 255.0)));
        out[3] = static_cast<std::uint8_t>(std::lround(a * 255.0));
        drawn = true;
      }
  }
  if (!drawn) return {};
  return layer;
}

}  // namespace mien::detail
