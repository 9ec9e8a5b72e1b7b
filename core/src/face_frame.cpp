#include "mien/face_frame.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "mien/error.h"
#include "mien/assert.h"

namespace mien {
namespace {

// Frames narrower than this are not faces; dividing by them would amplify rounding.
constexpr double kMinBase = 1e-6;

// Unit vectors of the face's own axes, in *pixel* coordinates (y down).
// In the paper's y-up coordinates the eye line points along (cos t, sin t) and the
// face's up axis along (-sin t, cos t). Flipping y (the one flip in mien) gives:
Vec2 eye_axis_pixels(double theta) { return {std::cos(theta), -std::sin(theta)}; }
Vec2 up_axis_pixels(double theta) { return {-std::sin(theta), -std::cos(theta)}; }

std::string point_text(std::size_t i, Vec2 p) {
  return "point " + std::to_string(i) + " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

}  // namespace

FaceFrame FaceFrame::of(const Shape& pixels, const Schema& schema) {
  const auto left = static_cast<std::size_t>(schema.frame_left());
  const auto right = static_cast<std::size_t>(schema.frame_right());
  if (pixels.size() <= std::max(left, right))
    throw DataError("face frame: the shape has " + std::to_string(pixels.size()) +
                    " points, the frame needs points " + std::to_string(left) + " and " +
                    std::to_string(right));
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (!std::isfinite(pixels[i].x) || !std::isfinite(pixels[i].y))
      throw DataError("face frame: " + point_text(i, pixels[i]) + " has a non-finite coordinate");

  const Vec2 a = pixels[left];
  const Vec2 b = pixels[right];
  // The eye line in y-up coordinates: (dx, -dy_pixels).
  const double dx = b.x - a.x;
  const double dy_up = -(b.y - a.y);
  FaceFrame f;
  f.base = std::hypot(dx, dy_up);
  if (!(f.base >= kMinBase))
    throw DataError("face frame: the frame points " + std::to_string(left) + " and " + std::to_string(right) +
                    " coincide (" + std::to_string(a.x) + ", " + std::to_string(a.y) + "); base is " +
                    std::to_string(f.base) + " px");
  f.theta = std::atan2(dy_up, dx);
  // The origin sits one base along the face's *down* axis from the eye midpoint.
  // In y-up terms: midpoint + base * (sin t, -cos t). The paper writes
  // (x0 - base sin t, y0 - base cos t); its x sign corresponds to theta measured the
  // other way round. Ours is checked by test: at theta = 0 the origin is straight
  // below the midpoint, and a face rotated counter-clockwise on screen has theta > 0.
  const Vec2 mid = 0.5 * (a + b);
  f.origin = mid - f.base * up_axis_pixels(f.theta);
  return f;
}

Vec2 FaceFrame::to_normalized(Vec2 pixel) const {
  // Translate to the origin, rotate by -theta (project on the face's axes), scale.
  const Vec2 d = pixel - origin;
  return {glm::dot(d, eye_axis_pixels(theta)) / base, glm::dot(d, up_axis_pixels(theta)) / base};
}

Vec2 FaceFrame::from_normalized(Vec2 normalized) const {
  return origin + base * (normalized.x * eye_axis_pixels(theta) + normalized.y * up_axis_pixels(theta));
}

Shape FaceFrame::to_normalized(const Shape& pixels) const {
  Shape out;
  out.reserve(pixels.size());
  for (Vec2 p : pixels) out.push_back(to_normalized(p));
  return out;
}

Shape FaceFrame::from_normalized(const Shape& normalized) const {
  Shape out;
  out.reserve(normalized.size());
  for (Vec2 p : normalized) out.push_back(from_normalized(p));
  return out;
}

std::vector<double> flatten(const Shape& s) {
  std::vector<double> v;
  v.reserve(2 * s.size());
  for (Vec2 p : s) {
    v.push_back(p.x);
    v.push_back(p.y);
  }
  return v;
}

Shape unflatten(const std::vector<double>& v) {
  MIEN_ASSERT_EQ(v.size() % 2, 0u, "unflatten: an even number of values");
  Shape s;
  s.reserve(v.size() / 2);
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) s.emplace_back(v[i], v[i + 1]);
  return s;
}

std::vector<double> normalized_displacement(const Shape& neutral_pixels, const Shape& expressive_pixels,
                                            const Schema& schema) {
  if (neutral_pixels.size() != schema.size() || expressive_pixels.size() != schema.size())
    throw DataError("displacement: expected two shapes of " + std::to_string(schema.size()) +
                    " points, got " + std::to_string(neutral_pixels.size()) + " (neutral) and " +
                    std::to_string(expressive_pixels.size()) + " (expressive)");
  return displacement_in_frames(FaceFrame::of(neutral_pixels, schema), neutral_pixels,
                                FaceFrame::of(expressive_pixels, schema), expressive_pixels);
}

std::vector<double> displacement_in_frames(const FaceFrame& neutral_frame, const Shape& neutral_pixels,
                                           const FaceFrame& expressive_frame, const Shape& expressive_pixels) {
  MIEN_ASSERT_EQ(expressive_pixels.size(), neutral_pixels.size(), "displacement_in_frames: two shapes of one size");
  const Shape n = neutral_frame.to_normalized(neutral_pixels);
  const Shape e = expressive_frame.to_normalized(expressive_pixels);
  std::vector<double> d;
  d.reserve(2 * n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    d.push_back(e[i].x - n[i].x);
    d.push_back(e[i].y - n[i].y);
  }
  return d;
}

Shape apply_normalized_displacement(const Shape& neutral_pixels, const std::vector<double>& displacement,
                                    const Schema& schema) {
  if (neutral_pixels.size() != schema.size() || displacement.size() != 2 * schema.size())
    throw DataError("apply displacement: expected " + std::to_string(schema.size()) + " points and " +
                    std::to_string(2 * schema.size()) + " displacement values, got " +
                    std::to_string(neutral_pixels.size()) + " and " + std::to_string(displacement.size()));
  for (std::size_t i = 0; i < displacement.size(); ++i)
    if (!std::isfinite(displacement[i]))
      throw DataError("apply displacement: value " + std::to_string(i) + " is not finite");
  const FaceFrame frame = FaceFrame::of(neutral_pixels, schema);
  Shape out;
  out.reserve(neutral_pixels.size());
  for (std::size_t i = 0; i < neutral_pixels.size(); ++i) {
    const Vec2 n = frame.to_normalized(neutral_pixels[i]);
    out.push_back(frame.from_normalized(n + Vec2(displacement[2 * i], displacement[2 * i + 1])));
  }
  return out;
}

}  // namespace mien
