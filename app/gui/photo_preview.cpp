#include "gui/photo_preview.h"

#include <algorithm>
#include <vector>

namespace mien::gui {

bool is_large_photo_file(const std::filesystem::path& photo) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(photo, ec);
  return !ec && bytes >= kLargePhotoBytes;
}

PixelSize reduced_size(int width, int height, int max_side) {
  const int longer = std::max(width, height);
  if (longer <= max_side) return {width, height};
  const int f = (longer + max_side - 1) / max_side;
  return {std::max(1, width / f), std::max(1, height / f)};
}

Image reduced_copy(const Image& image, int max_side) {
  const int longer = std::max(image.width, image.height);
  if (image.empty() || longer <= max_side) return {};
  const int f = (longer + max_side - 1) / max_side;  // whole factor: each output pixel a full block
  const int w = std::max(1, image.width / f), h = std::max(1, image.height / f);
  const int c = image.channels;
  Image out(w, h, c);
  std::vector<unsigned> sum(static_cast<std::size_t>(w) * static_cast<std::size_t>(c));
  const unsigned n = static_cast<unsigned>(f * f);
  for (int y = 0; y < h; ++y) {
    std::fill(sum.begin(), sum.end(), 0u);
    for (int dy = 0; dy < f; ++dy) {
      const auto* row = image.row(y * f + dy);
      for (int x = 0; x < w; ++x)
        for (int dx = 0; dx < f; ++dx)
          for (int k = 0; k < c; ++k)
            sum[static_cast<std::size_t>(x * c + k)] += row[static_cast<std::size_t>((x * f + dx) * c + k)];
    }
    auto* out_row = out.row(y);
    for (std::size_t i = 0; i < sum.size(); ++i) out_row[i] = static_cast<unsigned char>((sum[i] + n / 2) / n);
  }
  return out;
}

}  // namespace mien::gui
