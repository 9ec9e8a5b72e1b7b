// The smooth warp's dense mesh: a regular grid over the field's support (two triangles
// per cell), except for a band of cells around the mouth slit, which is triangulated
// again (Delaunay of its grid points and the slit's points, the slit kept as edges)
// and then cut along the slit: the slit's vertices are doubled, the triangles below it
// take the lower copies, and a strip of triangles, flat in the neutral face, joins the
// copies so that an opening mouth stays covered.
//
// Why a grid and not one Delaunay of everything: the grid is made in O(n), its
// triangles are as regular as triangles get (what the scanline warper likes), and only
// the band, a few hundred points, needs the general triangulation.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mesh_constraints.h"
#include "mien/error.h"
#include "smooth_geometry.h"

namespace mien::detail {
namespace {

/// Grid lines from lo to hi, `step` apart; the last gap is between half and one and a
/// half steps, so the lines end exactly at hi.
std::vector<double> grid_lines(double lo, double hi, double step) {
  std::vector<double> out;
  for (double v = lo; v < hi - 0.5 * step; v += step) out.push_back(v);
  out.push_back(hi);
  if (out.size() < 2) out.insert(out.begin(), lo);
  return out;
}

/// Index of the last line <= v (clamped to the valid cell range).
int cell_of(const std::vector<double>& lines, double v) {
  const auto it = std::upper_bound(lines.begin(), lines.end(), v);
  const int i = static_cast<int>(it - lines.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(lines.size()) - 2);
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::distance(p, a + t * ab);
}

Triangle counter_clockwise(const std::vector<Vec2>& v, Triangle t) {
  if (signed_area(v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                  v[static_cast<std::size_t>(t[2])]) < 0.0)
    std::swap(t[1], t[2]);
  return t;
}

}  // namespace

void build_dense_mesh(SmoothWarpRig& rig, Mesh& mesh) {
  const double s = rig.spacing_px;
  mesh = Mesh{};
  std::vector<Vec2>& vertices = mesh.vertices;
  std::vector<Triangle> triangles;

  // The support's bounding box in pixels (the grown ellipse, sampled), one step wider,
  // clipped to the image.
  double lo_x = rig.width, lo_y = rig.height, hi_x = 0.0, hi_y = 0.0;
  for (int k = 0; k < 256; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 256.0;
    const Vec2 n = rig.window_centre + rig.window_growth * Vec2{rig.window_axes.x * std::cos(angle),
                                                                rig.window_axes.y * std::sin(angle)};
    const Vec2 p = from_face(rig, n);
    lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y), hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
  }
  lo_x = std::clamp(std::floor(lo_x - s), 0.0, static_cast<double>(rig.width));
  lo_y = std::clamp(std::floor(lo_y - s), 0.0, static_cast<double>(rig.height));
  hi_x = std::clamp(std::ceil(hi_x + s), 0.0, static_cast<double>(rig.width));
  hi_y = std::clamp(std::ceil(hi_y + s), 0.0, static_cast<double>(rig.height));
  const std::vector<double> xs = grid_lines(lo_x, hi_x, s), ys = grid_lines(lo_y, hi_y, s);
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) vertices.push_back({xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)]});
  const auto grid = [nx](int i, int j) { return j * nx + i; };

  // The slit in pixels: rig.slit_line, from the left inner lip corner to the right one.
  std::vector<Vec2> slit_px;
  for (Vec2 n : rig.slit_line) slit_px.push_back(from_face(rig, n));
  const int pieces = static_cast<int>(slit_px.size()) - 1;

  // The band: the cells within 1.5 spacings of the slit's bounding box.
  double bx0 = slit_px[0].x, bx1 = bx0, by0 = slit_px[0].y, by1 = by0;
  for (Vec2 p : slit_px)
    bx0 = std::min(bx0, p.x), bx1 = std::max(bx1, p.x), by0 = std::min(by0, p.y), by1 = std::max(by1, p.y);
  const int i0 = cell_of(xs, bx0 - 1.5 * s), i1 = cell_of(xs, bx1 + 1.5 * s) + 1;
  const int j0 = cell_of(ys, by0 - 1.5 * s), j1 = cell_of(ys, by1 + 1.5 * s) + 1;

  // Cells outside the band: two triangles each.
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if (i >= i0 && i < i1 && j >= j0 && j < j1) continue;
      const int a = grid(i, j), b = grid(i + 1, j), c = grid(i + 1, j + 1), d = grid(i, j + 1);
      triangles.push_back(counter_clockwise(vertices, {a, b, c}));
      triangles.push_back(counter_clockwise(vertices, {a, c, d}));
    }

  // The band: its grid points (but those too close to the slit inside it) and the
  // slit's points, triangulated with the slit's segments kept as edges.
  std::vector<int> band_index;  // band point -> mesh vertex
  std::vector<Vec2> band_points;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Vec2 p = vertices[static_cast<std::size_t>(grid(i, j))];
      const bool boundary = i == i0 || i == i1 || j == j0 || j == j1;
      if (!boundary) {
        double near = HUGE_VAL;
        for (std::size_t q = 0; q + 1 < slit_px.size(); ++q)
          near = std::min(near, point_segment_distance(p, slit_px[q], slit_px[q + 1]));
        if (near < 0.45 * s) continue;
      }
      band_index.push_back(grid(i, j));
      band_points.push_back(p);
    }
  const int first_slit_band = static_cast<int>(band_points.size());
  std::vector<int> slit_vertex;  // the slit's points as mesh vertices (upper copies)
  for (Vec2 p : slit_px) {
    slit_vertex.push_back(static_cast<int>(vertices.size()));
    band_index.push_back(static_cast<int>(vertices.size()));
    band_points.push_back(p);
    vertices.push_back(p);
  }
  std::vector<Triangle> band = delaunay_triangulation(band_points);
  std::vector<std::pair<int, int>> slit_edges;
  for (int q = 0; q < pieces; ++q) slit_edges.emplace_back(first_slit_band + q, first_slit_band + q + 1);
  recover_edges(band_points, band, slit_edges);
  for (const auto& [u, w] : slit_edges)
    if (!has_edge(band, u, w))
      throw DataError("smooth warp: the mouth slit could not be kept as mesh edges (lip points " +
                      std::to_string(u - first_slit_band) + "-" + std::to_string(w - first_slit_band) +
                      " of the slit); the inner lip line may fold on itself");

  // The cut: the slit's inner points get lower copies; band triangles below the slit
  // take them.
  std::vector<int> lower_copy(slit_vertex.size());
  lower_copy.front() = slit_vertex.front();
  lower_copy.back() = slit_vertex.back();
  for (std::size_t q = 1; q + 1 < slit_vertex.size(); ++q) {
    lower_copy[q] = static_cast<int>(vertices.size());
    vertices.push_back(slit_px[q]);
  }
  for (Triangle t : band) {
    for (int& v : t) v = band_index[static_cast<std::size_t>(v)];
    bool touches = false;
    for (int v : t)
      if (v > slit_vertex.front() && v < slit_vertex.back()) touches = true;
    if (touches) {
      const Vec2 centroid = (vertices[static_cast<std::size_t>(t[0])] + vertices[static_cast<std::size_t>(t[1])] +
                             vertices[static_cast<std::size_t>(t[2])]) / 3.0;
      const Vec2 n = to_face(rig, centroid);
      if (n.y < slit_line_y(rig, std::clamp(n.x, rig.slit_line.front().x, rig.slit_line.back().x)))
        for (int& v : t)
          if (v > slit_vertex.front() && v < slit_vertex.back())
            v = lower_copy[static_cast<std::size_t>(v - slit_vertex.front())];
    }
    triangles.push_back(counter_clockwise(vertices, t));
  }

  // Sides: grid points by where they are; the slit's copies by what they are.
  rig.vertex_side.assign(vertices.size(), SlitSide::none);
  for (std::size_t q = 1; q + 1 < slit_vertex.size(); ++q) {
    rig.vertex_side[static_cast<std::size_t>(slit_vertex[q])] = SlitSide::upper;
    rig.vertex_side[static_cast<std::size_t>(lower_copy[q])] = SlitSide::lower;
  }

  // The strip between the copies, oriented as it is once the lips part (the lower copy
  // a pixel further down the face).
  std::vector<Vec2> opened = vertices;
  for (std::size_t q = 1; q + 1 < lower_copy.size(); ++q) opened[static_cast<std::size_t>(lower_copy[q])] += rig.down;
  std::vector<Triangle> strip;
  for (std::size_t q = 0; q + 1 < slit_vertex.size(); ++q) {
    const int u0 = slit_vertex[q], u1 = slit_vertex[q + 1], l0 = lower_copy[q], l1 = lower_copy[q + 1];
    if (u0 != l0) strip.push_back({u0, u1, l0});
    if (u1 != l1) strip.push_back({u1, l1, l0});
  }

  // Only triangles with a vertex that can move are kept (the others are the photo).
  std::vector<bool> moves(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v)
    moves[v] = rig.vertex_side[v] != SlitSide::none || support_window(rig, vertices[v], to_face(rig, vertices[v])) > 0.0;
  std::vector<Triangle> kept;
  for (const Triangle& t : triangles)
    if (moves[static_cast<std::size_t>(t[0])] || moves[static_cast<std::size_t>(t[1])] ||
        moves[static_cast<std::size_t>(t[2])])
      kept.push_back(t);
  const std::size_t strip_begin = kept.size();
  for (const Triangle& t : strip) kept.push_back(counter_clockwise(opened, t));

  // Compact: drop vertices no triangle uses.
  std::vector<int> remap(vertices.size(), -1);
  std::vector<Vec2> used;
  std::vector<SlitSide> used_side;
  for (Triangle& t : kept)
    for (int& v : t) {
      int& r = remap[static_cast<std::size_t>(v)];
      if (r < 0) {
        r = static_cast<int>(used.size());
        used.push_back(vertices[static_cast<std::size_t>(v)]);
        used_side.push_back(rig.vertex_side[static_cast<std::size_t>(v)]);
      }
      v = r;
    }
  rig.slit_upper.clear();
  rig.slit_lower.clear();
  for (std::size_t q = 0; q < slit_vertex.size(); ++q) {
    rig.slit_upper.push_back(remap[static_cast<std::size_t>(slit_vertex[q])]);
    rig.slit_lower.push_back(remap[static_cast<std::size_t>(lower_copy[q])]);
  }
  rig.strip_triangles.clear();
  for (std::size_t t = strip_begin; t < kept.size(); ++t) rig.strip_triangles.push_back(static_cast<int>(t));
  rig.vertex_side = std::move(used_side);
  mesh.vertices = std::move(used);
  mesh.triangles = std::move(kept);
  mesh.landmark_count = 0;
}

}  // namespace mien::detail
