#pragma once
// The paper's face frame (section 2.1) and its inverse (eqs. 5-8).
//
// base   = |p12 - p14| (inner eye corners), in pixels.
// theta  = inclination of the line p12 -> p14 against the image horizontal, measured in
//          the paper's y-up convention (counter-clockwise positive as seen on screen).
// origin = one base below the midpoint of p12 and p14, along the face's own vertical
//          axis (roughly the nose top), in pixels.
// Normalized coordinates: x along the eye line (towards image-right), y up along the
// face, in units of base. The midpoint of the inner eye corners is (0, 1).
//
// This is the ONE place where image y-down meets the paper's y-up: to_normalized flips
// the sign of y, from_normalized flips it back. Nothing else in mien does.

#include "mien/schema.h"
#include "mien/types.h"

namespace mien {

struct FaceFrame {
  Vec2 origin{0.0, 0.0};  ///< pixels
  double base = 1.0;      ///< pixels
  double theta = 0.0;     ///< radians, y-up convention

  /// Frame of a shape in pixels. DataError when the frame points coincide (base below
  /// 1e-6 px) or any coordinate is not finite.
  static FaceFrame of(const Shape& pixels, const Schema& schema = Schema::fcp30());

  Vec2 to_normalized(Vec2 pixel) const;
  Vec2 from_normalized(Vec2 normalized) const;
  Shape to_normalized(const Shape& pixels) const;
  Shape from_normalized(const Shape& normalized) const;
};

/// Flattens a shape to (x0, y0, x1, y1, ...): the layout of the paper's 60-vector.
std::vector<double> flatten(const Shape& s);
Shape unflatten(const std::vector<double>& v);

/// The paper's steps per expressive/neutral pair: both normalized in their *own* frame,
/// displacement = expressive - neutral (normalized units), 2N values.
std::vector<double> normalized_displacement(const Shape& neutral_pixels,
                                            const Shape& expressive_pixels,
                                            const Schema& schema = Schema::fcp30());

/// Eqs. 5-8: add a normalized displacement (already de-standardized) to the neutral
/// face's normalized coordinates, de-normalize with the neutral face's frame. Pixels.
Shape apply_normalized_displacement(const Shape& neutral_pixels,
                                    const std::vector<double>& displacement,
                                    const Schema& schema = Schema::fcp30());

}  // namespace mien
