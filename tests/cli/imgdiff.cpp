// mien_test_imgdiff A.png B.png [--region x0,y0,x1,y1 | --around ANN.json --points i-j --pad P]
//                   [--max-diff N] [--min-mean-diff M]
// Compares two images (same size and channels) inside a region (default: whole image)
// and prints "max=<max channel difference> mean=<mean> differing=<pixels>". Exit 0 when
// the stated bounds hold, 1 when not, 2 on bad usage. Used by the CLI end-to-end tests.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "image_compare.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s A.png B.png [options]\n", argv[0]);
    return 2;
  }
  try {
    const mien::Image a = mien::load_image(argv[1]);
    const mien::Image b = mien::load_image(argv[2]);
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
      std::printf("size/channels differ: %dx%dx%d vs %dx%dx%d\n", a.width, a.height, a.channels, b.width,
                  b.height, b.channels);
      return 1;
    }
    double x0 = 0, y0 = 0, x1 = a.width, y1 = a.height;
    double max_allowed = -1, min_mean = -1;
    std::string around;
    int first = 0, last = -1;
    double pad = 0;
    for (int i = 3; i < argc; ++i) {
      const std::string w = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error("missing value after " + w);
        return argv[++i];
      };
      if (w == "--region") {
        if (std::sscanf(next().c_str(), "%lf,%lf,%lf,%lf", &x0, &y0, &x1, &y1) != 4)
          throw std::runtime_error("--region x0,y0,x1,y1");
      } else if (w == "--around") {
        around = next();
      } else if (w == "--points") {
        if (std::sscanf(next().c_str(), "%d-%d", &first, &last) != 2) throw std::runtime_error("--points i-j");
      } else if (w == "--pad") {
        pad = std::atof(next().c_str());
      } else if (w == "--max-diff") {
        max_allowed = std::atof(next().c_str());
      } else if (w == "--min-mean-diff") {
        min_mean = std::atof(next().c_str());
      } else {
        throw std::runtime_error("unknown option " + w);
      }
    }
    if (!around.empty()) {
      const mien::Shape pts = mien::read_fcp30(around);
      if (last < first) last = static_cast<int>(pts.size()) - 1;
      x0 = y0 = 1e9;
      x1 = y1 = -1e9;
      for (int k = first; k <= last; ++k) {
        x0 = std::min(x0, pts[k].x), y0 = std::min(y0, pts[k].y);
        x1 = std::max(x1, pts[k].x), y1 = std::max(y1, pts[k].y);
      }
      x0 -= pad, y0 -= pad, x1 += pad, y1 += pad;
    }
    const int ix0 = std::clamp(static_cast<int>(std::floor(x0)), 0, a.width);
    const int iy0 = std::clamp(static_cast<int>(std::floor(y0)), 0, a.height);
    const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)), 0, a.width);
    const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)), 0, a.height);
    const mien::test::ImageDifference d = mien::test::compare_images(
        a, b, [&](int x, int y) { return x >= ix0 && x < ix1 && y >= iy0 && y < iy1; });
    const int max_diff = d.max;
    const double mean = d.mean;
    const auto differing = static_cast<long>(d.differing);
    std::printf("region=%d,%d,%d,%d max=%d mean=%.4f differing=%ld\n", ix0, iy0, ix1, iy1, max_diff, mean, differing);
    if (max_allowed >= 0 && max_diff > max_allowed) return 1;
    if (min_mean >= 0 && mean < min_mean) return 1;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mien_test_imgdiff: %s\n", e.what());
    return 2;
  }
}
