// mien warp: the bare landmark warp, for any two point sets of equal size.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "mien/paths.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/mesh.h"

namespace mien::cli {

int cmd_warp(const Args& args) {
  ArgParser p("warp", "Warp an image so that the points of --from move onto the points of --to.");
  p.option("image", "IMG", "image to warp (PNG or JPEG)")
      .option("from", "A", "source points (.pts, .tem or .json; any count)")
      .option("to", "B", "destination points, same count and order as --from")
      .option("triangles", "T.txt", "triangles as 'i j k' lines over the points (default: Delaunay over the "
                                     "points plus image-border anchors)")
      .option("backend", "cpu|gl", "warp on the CPU (default) or on the GPU through OSMesa")
      .option("repeat", "N", "warp N times and print the median warp-only time as warp_ms=<median>")
      .option("output", "OUT.png", "the PNG to write", "o");
  if (!p.parse(args)) return 0;
  const std::string image_path = p.required("image");
  const std::string from_path = p.required("from");
  const std::string to_path = p.required("to");
  const std::string out = p.required("output");
  Backend backend = parse_backend(p.value_or("backend", "cpu"));
  const int repeat = p.int_value("repeat", 1);
  if (repeat < 1 || repeat > 10000)
    throw UsageError("--repeat: expected a count from 1 to 10000, got " + std::to_string(repeat));
  require_extension(out, ".png", "--output");
  refuse_outputs_over_inputs({{"--output", out}}, {{"--image", image_path},
                                                  {"--from", from_path},
                                                  {"--to", to_path},
                                                  {"--triangles", p.value_or("triangles", "")}});

  const Image image = load_image(image_path);
  const Shape from = read_point_file(from_path).points;
  const Shape to = read_point_file(to_path).points;
  if (from.size() != to.size())
    throw FileError(to_path, "has " + std::to_string(to.size()) + " points but " + from_path + " has " +
                                 std::to_string(from.size()));
  check_points_fit(from, image, from_path, kWarpMargin);
  check_points_fit(to, image, to_path, kWarpMargin);
  check_distinct_points(from, from_path);

  std::vector<Vec2> from_vertices, to_vertices;
  std::vector<Triangle> triangles;
  if (const auto tri_path = p.value("triangles")) {
    // The user's topology over exactly their points: no anchors are added.
    from_vertices = from;
    to_vertices = to;
    triangles = read_triangles(*tri_path, from.size());
  } else {
    const Mesh mesh = build_point_mesh(from, image.width, image.height);
    from_vertices = mesh.vertices;
    to_vertices = moved_vertices(mesh, to);
    triangles = mesh.triangles;
  }
  const auto folds = find_foldovers(triangles, from_vertices, to_vertices);
  if (!folds.empty())
    std::fprintf(stderr, "mien warp: warning: %zu triangle(s) fold over between --from and --to\n", folds.size());

  Image result;
  Backend used = Backend::cpu;
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    result = warp_on(backend, image, from_vertices, to_vertices, triangles, &used);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (used != backend) backend = used;  // fell back: warn once, then time the CPU path
  }
  save_png(out, result);
  std::printf("wrote %s (%dx%d, %zu points, %zu triangles, %s)\n", out.c_str(), result.width, result.height,
              from.size(), triangles.size(), used == Backend::gl ? "gl" : "cpu");
  if (p.has("repeat")) {
    std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
    std::printf("warp_ms=%.3f\n", ms[ms.size() / 2]);
  }
  return 0;
}

}  // namespace mien::cli
