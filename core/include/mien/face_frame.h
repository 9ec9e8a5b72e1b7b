#pragma once
// The paper's face frame (section 2.1) and its inverse (eqs. 5-8).
//
// base   = |p12 - p14| (inner eye corners), in pixels.
// theta  = inclination of the line p12 -> p14 against the image horizontal, measured in
//          the paper's y-up convention (counter-clockwise positive as seen on screen).
// origin = one base below the midpoint of p12 and p14, along the face's own vertical
//          axis (roughly the nose top), in pixels:
//            origin = mid + base * (sin theta, cos theta)      (pixels, y down)
//          i.e. mid + base * (sin theta, -cos theta) in the paper's y-up frame. The paper
//          prints (x0 - base sin theta, y0 - base cos theta); its x sign matches a theta
//          measured clockwise. With our counter-clockwise theta, a face turned +10 deg on
//          screen has its chin (and origin) swung to the image right, as it must be
//          (tested with an explicitly rotated face in test_face_frame.cpp).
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

  /// Frame of a shape in pixels (needs at least the schema's frame points; all points
  /// are checked). DataError when the frame points coincide (base below 1e-6 px), the
  /// shape is too short, or any coordinate is not finite.
  static FaceFrame of(const Shape& pixels, const Schema& schema = Schema::fcp30());

  /// Pixels -> normalized: translate by -origin, rotate by -theta, divide by base, y up.
  Vec2 to_normalized(Vec2 pixel) const;
  /// Normalized -> pixels, the exact inverse (eqs. 6-8).
  Vec2 from_normalized(Vec2 normalized) const;
  Shape to_normalized(const Shape& pixels) const;
  Shape from_normalized(const Shape& normalized) const;
};

/// Flattens a shape to (x0, y0, x1, y1, ...): the layout of the paper's 60-vector.
std::vector<double> flatten(const Shape& s);
/// The inverse of flatten; an even number of values (asserted).
Shape unflatten(const std::vector<double>& v);

/// The paper's steps per expressive/neutral pair: both normalized in their *own* frame,
/// displacement = expressive - neutral (normalized units), 2N values (x0, y0, x1, ...).
/// Standardization (dividing by per-coordinate spreads) belongs to the model, not here.
/// DataError when either shape is not schema.size() points or its frame is degenerate.
std::vector<double> normalized_displacement(const Shape& neutral_pixels,
                                            const Shape& expressive_pixels,
                                            const Schema& schema = Schema::fcp30());

/// normalized_displacement with each face normalized in the frame given for it (the
/// evaluation's ablations pass frames without rotation or scale). The shapes must have
/// equal sizes (asserted).
std::vector<double> displacement_in_frames(const FaceFrame& neutral_frame, const Shape& neutral_pixels,
                                           const FaceFrame& expressive_frame, const Shape& expressive_pixels);

/// Eqs. 5-8: add a normalized displacement (already de-standardized) to the neutral
/// face's normalized coordinates, de-normalize with the neutral face's frame. Pixels.
/// Commutes with similarity transforms of the neutral face (rotation, scale, shift).
/// DataError for a wrong size, a non-finite value or a degenerate neutral frame.
Shape apply_normalized_displacement(const Shape& neutral_pixels,
                                    const std::vector<double>& displacement,
                                    const Schema& schema = Schema::fcp30());

}  // namespace mien
