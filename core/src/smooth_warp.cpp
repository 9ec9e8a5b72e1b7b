// The smooth warp's field (smooth_warp.h): its centres, the slit's potential, the
// thin-plate spline system, and the per-vertex rows that make a frame one small
// matrix product.

#include "mien/smooth_warp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/schema.h"
#include "smooth_geometry.h"

namespace mien {
namespace {

using detail::from_face;
using detail::to_face;

/// Lagrange weights at parameter t of the quadratic through nodes 0, m, 1.
std::array<double, 3> quadratic_weights(double t, double m) {
  return {(t - m) * (t - 1.0) / m, t * (t - 1.0) / (m * (m - 1.0)), t * (t - m) / (1.0 - m)};
}

/// Where the middle point of a lid or lip lies between its corners, as a fraction of
/// the corner-to-corner axis (kept inside (0.2, 0.8) so the quadratic stays a curve).
double middle_parameter(Vec2 from, Vec2 middle, Vec2 to) {
  const Vec2 axis = to - from;
  const double len2 = glm::dot(axis, axis);
  const double m = len2 > 0.0 ? glm::dot(middle - from, axis) / len2 : 0.5;
  return std::clamp(m, 0.2, 0.8);
}

/// The quadratic y(x) through three points (normalized), x0 < x1 < x2 required.
SlitCurve quadratic_through(Vec2 p0, Vec2 p1, Vec2 p2) {
  SlitCurve k;
  k.x_left = p0.x;
  k.x_right = p2.x;
  // Newton form, expanded to a + b x + c x^2.
  const double d01 = (p1.y - p0.y) / (p1.x - p0.x);
  const double d12 = (p2.y - p1.y) / (p2.x - p1.x);
  k.c = (d12 - d01) / (p2.x - p0.x);
  k.b = d01 - k.c * (p0.x + p1.x);
  k.a = p0.y - k.b * p0.x - k.c * p0.x * p0.x;
  return k;
}

class CentreBuilder {
 public:
  CentreBuilder(const Shape& neutral, const Schema& schema) : neutral_(neutral), schema_(schema) {}

  int index(const char* name) const {
    const int i = schema_.index_of(name);
    if (i < 0) throw DataError(std::string("smooth warp: the schema has no point '") + name + "'");
    return i;
  }

  /// A centre on the quadratic through three FCPs (from, middle, to) at parameter t.
  void derived(const char* what, SlitSide side, int from, int middle, int to, double t, std::vector<FieldCentre>& out) const {
    const Vec2 a = neutral_[static_cast<std::size_t>(from)], m = neutral_[static_cast<std::size_t>(middle)];
    const Vec2 b = neutral_[static_cast<std::size_t>(to)];
    const auto w = quadratic_weights(t, middle_parameter(a, m, b));
    FieldCentre c;
    c.neutral = w[0] * a + w[1] * m + w[2] * b;
    c.side = side;
    c.terms = {{from, w[0]}, {middle, w[1]}, {to, w[2]}};
    c.what = what;
    out.push_back(c);
  }

 private:
  const Shape& neutral_;
  const Schema& schema_;
};

SlitSide side_by_name(const std::string& name) {
  if (name.rfind("lip.upper.", 0) == 0 || name == "lip.inner.upper") return SlitSide::upper;
  if (name.rfind("lip.lower.", 0) == 0 || name == "lip.inner.lower") return SlitSide::lower;
  return SlitSide::none;
}

/// S's kernel row at a point (normalized): phi(distance to each spline point), 1, x, y.
void kernel_row(const SmoothWarpRig& rig, Vec2 e, double* row) {
  const std::size_t m = rig.spline_points.size();
  for (std::size_t j = 0; j < m; ++j) row[j] = detail::tps_kernel(glm::distance(e, rig.spline_points[j]));
  row[m] = 1.0;
  row[m + 1] = e.x;
  row[m + 2] = e.y;
}

/// The rows (smooth_warp.h, vertex_weights) of a list of points (pixels) with their
/// sides: per point, window * (S's cardinal functions spread over the centres they
/// merge, then H minus S's interpolation of the centres' H for the opening).
std::vector<float> field_rows(const SmoothWarpRig& rig, const std::vector<Vec2>& points,
                              const std::vector<SlitSide>& sides) {
  const Eigen::Index m = static_cast<Eigen::Index>(rig.spline_points.size());
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  const Eigen::Index centres = static_cast<Eigen::Index>(rig.centres.size());
  const Eigen::Map<const Eigen::MatrixXd> inverse(rig.inverse.data(), m + 3, m + 3);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> kernel(n, m + 3);
  Eigen::VectorXd window(n), potential(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    const Vec2 pixel = points[static_cast<std::size_t>(v)];
    const Vec2 face = to_face(rig, pixel);
    window[v] = detail::support_window(rig, pixel, face);
    potential[v] = detail::slit_potential(rig, face, sides[static_cast<std::size_t>(v)]);
    kernel_row(rig, face, kernel.row(v).data());
  }
  const Eigen::MatrixXd cardinal = kernel * inverse.leftCols(m);  // n x m
  const Eigen::Map<const Eigen::VectorXd> spline_opening(rig.spline_opening.data(), m);
  const Eigen::VectorXd opening = potential - cardinal * spline_opening;
  std::vector<float> out(static_cast<std::size_t>(n * (centres + 1)));
  for (Eigen::Index v = 0; v < n; ++v) {
    float* row = out.data() + v * (centres + 1);
    for (Eigen::Index i = 0; i < centres; ++i) {
      const int k = rig.centre_spline[static_cast<std::size_t>(i)];
      row[i] = static_cast<float>(window[v] * cardinal(v, k) / rig.spline_members[static_cast<std::size_t>(k)]);
    }
    row[centres] = static_cast<float>(window[v] * opening[v]);
  }
  return out;
}

/// rows (count x moves) times the moves.
void apply_rows(const std::vector<float>& rows, std::size_t count, const std::vector<Vec2>& moves_in,
                std::vector<Vec2>& out) {
  const Eigen::Index m = static_cast<Eigen::Index>(moves_in.size());
  Eigen::Matrix<float, Eigen::Dynamic, 2> moves(m, 2);
  for (Eigen::Index j = 0; j < m; ++j) {
    moves(j, 0) = static_cast<float>(moves_in[static_cast<std::size_t>(j)].x);
    moves(j, 1) = static_cast<float>(moves_in[static_cast<std::size_t>(j)].y);
  }
  const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> w(
      rows.data(), static_cast<Eigen::Index>(count), m);
  const Eigen::Matrix<float, Eigen::Dynamic, 2> d = w * moves;
  out.resize(count);
  for (std::size_t v = 0; v < count; ++v)
    out[v] = {d(static_cast<Eigen::Index>(v), 0), d(static_cast<Eigen::Index>(v), 1)};
}

}  // namespace

double default_dense_spacing(double base_px) {
  // base/8 (10 px on a 1024 px face photo): the field's piecewise-linear error stays
  // under 0.2 px there. On smaller faces the spacing stays at 8 px or more: the CPU
  // warper pays about 40 ns per triangle row, and at 5 px a 512 px photo's mesh had
  // spans of 2.7 pixels on average and warped slower than a remap of the whole photo
  // (bench/opencv_warp.cpp); the 8 px mesh's result differs from the 5 px one by a
  // PSNR of 56-60 dB on London faces at 512 px. Never coarser than base/5 (tiny faces
  // keep about as many triangles as large ones), never over 12 px (large photos).
  return std::clamp(base_px / 8.0, std::min(8.0, base_px / 5.0), 12.0);
}

SmoothWarpRig build_smooth_warp(const Shape& neutral, int width, int height, Mesh& mesh, double spacing_px) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size())
    throw DataError("smooth warp: needs the " + std::to_string(schema.size()) + " FCP30 points, got " +
                    std::to_string(neutral.size()));
  if (width <= 0 || height <= 0) throw DataError("smooth warp: the photo has no pixels");
  const FaceFrame frame = FaceFrame::of(neutral, schema);  // DataError for a degenerate frame
  SmoothWarpRig rig;
  rig.width = width;
  rig.height = height;
  rig.frame_origin = frame.origin;
  rig.frame_base = frame.base;
  rig.frame_theta = frame.theta;
  rig.down = glm::normalize(frame.from_normalized({0.0, -1.0}) - frame.from_normalized({0.0, 0.0}));
  rig.spacing_px = spacing_px > 0.0 ? spacing_px : default_dense_spacing(frame.base);
  const Shape face = frame.to_normalized(neutral);
  const CentreBuilder names(neutral, schema);

  // The slit: from the left inner lip corner to the right one, through the lower inner
  // lip when the mouth is open, through the middle of the inner lips when it is closed
  // (blended between 0 and 0.08 base of opening).
  const int corner_l = names.index("lip.inner.L"), corner_r = names.index("lip.inner.R");
  rig.opening_upper = names.index("lip.inner.upper");
  rig.opening_lower = names.index("lip.inner.lower");
  const Vec2 cl = face[static_cast<std::size_t>(corner_l)], cr = face[static_cast<std::size_t>(corner_r)];
  if (!(cr.x - cl.x > 1e-3))
    throw DataError("smooth warp: the inner lip corners (points " + std::to_string(corner_l) + " and " +
                    std::to_string(corner_r) + ") are not left and right of each other on the face");
  const auto middle_on = [&](Vec2 p) {
    const double lo = cl.x + 0.2 * (cr.x - cl.x), hi = cl.x + 0.8 * (cr.x - cl.x);
    return Vec2{std::clamp(p.x, lo, hi), p.y};
  };
  const Vec2 up = middle_on(face[static_cast<std::size_t>(rig.opening_upper)]);
  const Vec2 low = middle_on(face[static_cast<std::size_t>(rig.opening_lower)]);
  const double closed = std::clamp(1.0 - (up.y - low.y) / 0.08, 0.0, 1.0);
  const Vec2 middle = middle_on(low + 0.5 * closed * (up - low));
  rig.slit = quadratic_through(cl, middle, cr);
  rig.upper_inner_lip = quadratic_through(cl, up, cr);
  // Its points, about 0.6 spacing apart at even steps of x, and H's density there: the
  // quadratic that is 0 at the corners and 1 under the inner lips' centre.
  const double slit_px = frame.base * glm::distance(cl, cr);
  const int pieces = std::max(4, static_cast<int>(std::ceil(slit_px / (0.6 * rig.spacing_px))));
  const double m = (middle.x - cl.x) / (cr.x - cl.x);
  for (int q = 0; q <= pieces; ++q) {
    const double t = static_cast<double>(q) / pieces;
    const double x = cl.x + t * (cr.x - cl.x);
    rig.slit_line.push_back({x, rig.slit.y(x)});
    rig.slit_density.push_back(q == 0 || q == pieces ? 0.0 : t * (1.0 - t) / (m * (1.0 - m)));
  }

  // Centres: the FCPs, then lids, chin and jaw; anchors after the window.
  for (std::size_t i = 0; i < neutral.size(); ++i) {
    FieldCentre c;
    c.neutral = neutral[i];
    c.side = side_by_name(schema.point(i).name);
    c.terms = {{static_cast<int>(i), 1.0}};
    c.what = "fcp";
    rig.centres.push_back(c);
  }
  for (const char* eye : {"L", "R"}) {
    const std::string e = std::string("eye.") + eye + ".";
    const int outer = names.index((e + "outer").c_str()), inner = names.index((e + "inner").c_str());
    const int top = names.index((e + "top").c_str()), bottom = names.index((e + "bottom").c_str());
    for (double t : {0.25, 0.75}) {
      names.derived("lid", SlitSide::none, outer, top, inner, t, rig.centres);
      names.derived("lid", SlitSide::none, outer, bottom, inner, t, rig.centres);
    }
  }
  // The derived points (the same as the triangle mode's mesh has): chin and jaw,
  // nasolabial region, nose, cheeks.
  rig.derived = place_derived_points(neutral, schema);
  for (std::size_t k = 0; k < rig.derived.size(); ++k) {
    FieldCentre c;
    c.neutral = rig.derived[k].neutral;
    c.derived = static_cast<int>(k);
    c.what = rig.derived[k].kind;
    rig.centres.push_back(c);
  }

  // The window: an ellipse through the corners of the centres' bounding box (in the
  // face frame), grown 1.3 times for the support; anchors on the grown ellipse.
  Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
  for (const FieldCentre& c : rig.centres) {
    const Vec2 n = to_face(rig, c.neutral);
    lo = glm::min(lo, n);
    hi = glm::max(hi, n);
  }
  rig.window_centre = 0.5 * (lo + hi);
  rig.window_axes = glm::max(0.5 * (hi - lo), Vec2{0.25, 0.25}) * std::numbers::sqrt2;
  rig.window_growth = 1.3;
  rig.border_margin_px = 0.25 * frame.base;
  constexpr int kAnchors = 24;
  for (int a = 0; a < kAnchors; ++a) {
    const double angle = 2.0 * std::numbers::pi * (a + 0.5) / kAnchors;
    FieldCentre c;
    c.neutral = from_face(rig, rig.window_centre + rig.window_growth * Vec2{rig.window_axes.x * std::cos(angle),
                                                                             rig.window_axes.y * std::sin(angle)});
    c.what = "anchor";
    rig.centres.push_back(c);
  }

  // S's points: centres within 0.01 base of an earlier one join it (a closed mouth's
  // inner lips; an annotation with two points on one pixel), so the system stays
  // regular; each S point carries its members' mean H.
  for (const FieldCentre& c : rig.centres) {
    const Vec2 n = to_face(rig, c.neutral);
    const double h = detail::slit_potential(rig, n, c.side);
    int found = -1;
    for (std::size_t k = 0; k < rig.spline_points.size() && found < 0; ++k)
      if (glm::distance(rig.spline_points[k], n) < 0.01) found = static_cast<int>(k);
    if (found < 0) {
      found = static_cast<int>(rig.spline_points.size());
      rig.spline_points.push_back(n);
      rig.spline_members.push_back(0);
      rig.spline_opening.push_back(0.0);
    }
    const auto k = static_cast<std::size_t>(found);
    rig.spline_opening[k] = (rig.spline_opening[k] * rig.spline_members[k] + h) / (rig.spline_members[k] + 1);
    ++rig.spline_members[k];
    rig.centre_spline.push_back(found);
  }

  // The TPS system [K P; P^T 0] over S's points, solved once.
  const Eigen::Index ms = static_cast<Eigen::Index>(rig.spline_points.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(ms + 3, ms + 3);
  std::vector<double> row(static_cast<std::size_t>(ms + 3));
  for (Eigen::Index i = 0; i < ms; ++i) {
    kernel_row(rig, rig.spline_points[static_cast<std::size_t>(i)], row.data());
    for (Eigen::Index j = 0; j < ms + 3; ++j) system(i, j) = row[static_cast<std::size_t>(j)];
    for (Eigen::Index j = 0; j < 3; ++j) system(ms + j, i) = row[static_cast<std::size_t>(ms + j)];
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (!lu.isInvertible() || lu.rcond() < 1e-13)
    throw DataError("smooth warp: the field's system is singular (reciprocal condition " +
                    std::to_string(lu.rcond()) + "); are all the FCPs on one line?");
  const Eigen::MatrixXd inverse = lu.inverse();
  rig.inverse.assign(inverse.data(), inverse.data() + inverse.size());

  // The dense mesh, then the rows of its moving vertices and of the upper lip line.
  detail::build_dense_mesh(rig, mesh);
  std::vector<Vec2> moving;
  std::vector<SlitSide> moving_sides;
  rig.vertex_row.assign(mesh.vertices.size(), -1);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec2 p = mesh.vertices[v];
    if (rig.vertex_side[v] == SlitSide::none && detail::support_window(rig, p, to_face(rig, p)) <= 0.0) continue;
    rig.vertex_row[v] = static_cast<int>(moving.size());
    moving.push_back(p);
    moving_sides.push_back(rig.vertex_side[v]);
  }
  rig.vertex_weights = field_rows(rig, moving, moving_sides);
  rig.upper_lip_line.clear();
  for (const Vec2 n : rig.slit_line) rig.upper_lip_line.push_back(from_face(rig, {n.x, rig.upper_inner_lip.y(n.x)}));
  rig.upper_lip_weights =
      field_rows(rig, rig.upper_lip_line, std::vector<SlitSide>(rig.upper_lip_line.size(), SlitSide::upper));
  return rig;
}

std::vector<Vec2> centre_displacements(const SmoothWarpRig& rig, const Shape& neutral, const Shape& points) {
  const auto move = [&](int p) {
    return points[static_cast<std::size_t>(p)] - neutral[static_cast<std::size_t>(p)];
  };
  std::vector<Vec2> moves(neutral.size());
  for (std::size_t i = 0; i < neutral.size(); ++i) moves[i] = move(static_cast<int>(i));
  std::vector<Vec2> out;
  out.reserve(rig.centres.size() + 1);
  for (const FieldCentre& c : rig.centres) {
    Vec2 d{0.0, 0.0};
    if (c.derived >= 0) {
      d = derived_motion(rig.derived[static_cast<std::size_t>(c.derived)], moves, rig.down);
    } else {
      for (const CentreTerm& t : c.terms) d += t.weight * move(t.point);
    }
    out.push_back(d);
  }
  out.push_back(move(rig.opening_upper) - move(rig.opening_lower));
  return out;
}

std::vector<Vec2> smooth_moved_vertices(const SmoothWarpRig& rig, const std::vector<Vec2>& vertices,
                                        const std::vector<Vec2>& centre_moves) {
  std::vector<Vec2> moves;
  std::size_t rows = 0;
  for (int r : rig.vertex_row) rows += r >= 0;
  apply_rows(rig.vertex_weights, rows, centre_moves, moves);
  std::vector<Vec2> out = vertices;
  for (std::size_t v = 0; v < out.size(); ++v)
    if (const int r = rig.vertex_row[v]; r >= 0) out[v] += moves[static_cast<std::size_t>(r)];
  return out;
}

Vec2 smooth_field_at(const SmoothWarpRig& rig, Vec2 point, SlitSide side, const std::vector<Vec2>& centre_moves) {
  // The same row as a vertex gets, in double precision.
  const std::size_t ms = rig.spline_points.size(), n = ms + 3;
  const Vec2 face = to_face(rig, point);
  const double window = detail::support_window(rig, point, face);
  if (window <= 0.0) return {0.0, 0.0};
  std::vector<double> row(n);
  kernel_row(rig, face, row.data());
  std::vector<double> cardinal(ms, 0.0);
  for (std::size_t j = 0; j < ms; ++j)
    for (std::size_t k = 0; k < n; ++k) cardinal[j] += row[k] * rig.inverse[j * n + k];  // column-major
  double opening = detail::slit_potential(rig, face, side);
  for (std::size_t j = 0; j < ms; ++j) opening -= cardinal[j] * rig.spline_opening[j];
  Vec2 d = opening * centre_moves.back();
  for (std::size_t i = 0; i < rig.centres.size(); ++i) {
    const auto k = static_cast<std::size_t>(rig.centre_spline[i]);
    d += cardinal[k] / rig.spline_members[k] * centre_moves[i];
  }
  return window * d;
}

std::vector<int> smooth_foldovers(const SmoothWarpRig& rig, const Mesh& mesh, const std::vector<Vec2>& moved) {
  std::vector<int> out = find_foldovers(mesh.triangles, mesh.vertices, moved);
  for (int t : rig.strip_triangles) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const double area = signed_area(moved[static_cast<std::size_t>(tri[0])], moved[static_cast<std::size_t>(tri[1])],
                                    moved[static_cast<std::size_t>(tri[2])]);
    // A hair of tolerance: lips that stay closed keep the strip flat up to rounding.
    if (area < -1e-6 * rig.spacing_px * rig.spacing_px) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void smooth_lip_lines(const SmoothWarpRig& rig, const Shape& neutral, const Shape& points, std::vector<Vec2>& upper,
                      std::vector<Vec2>& lower) {
  const std::vector<Vec2> moves = centre_displacements(rig, neutral, points);
  const std::size_t width = moves.size(), n = rig.slit_lower.size();
  // The slit's lower copies: their rows of vertex_weights, at their mesh positions.
  lower.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const float* row = rig.vertex_weights.data() +
                       static_cast<std::size_t>(rig.vertex_row[static_cast<std::size_t>(rig.slit_lower[q])]) * width;
    Vec2 d{0.0, 0.0};
    for (std::size_t j = 0; j < width; ++j) d += static_cast<double>(row[j]) * moves[j];
    lower[q] = from_face(rig, rig.slit_line[q]) + d;
  }
  std::vector<Vec2> carried;
  apply_rows(rig.upper_lip_weights, rig.upper_lip_line.size(), moves, carried);
  upper.resize(n);
  for (std::size_t q = 0; q < n; ++q) upper[q] = rig.upper_lip_line[q] + carried[q];
  upper.front() = lower.front();
  upper.back() = lower.back();
}

}  // namespace mien
