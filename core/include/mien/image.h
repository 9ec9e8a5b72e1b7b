#pragma once
// 8-bit images and their I/O (stb_image in, stb_image_write out).

#include <cstdint>
#include <filesystem>
#include <vector>

namespace mien {

/// Row-major, top row first, interleaved channels (1 = grey, 3 = RGB, 4 = RGBA).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h, int c, std::uint8_t fill = 0);
  bool empty() const { return pixels.empty(); }
  std::size_t stride() const { return static_cast<std::size_t>(width) * channels; }
  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * stride(); }
  const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * stride(); }
  std::uint8_t& at(int x, int y, int c) { return row(y)[x * channels + c]; }
  std::uint8_t at(int x, int y, int c) const { return row(y)[x * channels + c]; }
  bool operator==(const Image&) const = default;
};

/// Largest width or height accepted; checked from the header before any allocation.
inline constexpr int kMaxImageSide = 16384;

/// Loads PNG or JPEG. `channels` 0 keeps the file's own count. FileError for a missing
/// file, an unreadable/truncated/corrupt image, or one whose header claims a side
/// above kMaxImageSide.
Image load_image(const std::filesystem::path& path, int channels = 0);

/// Writes a PNG atomically (temporary file beside it, then rename). FileError on failure.
void save_png(const std::filesystem::path& path, const Image& image);

/// Converts between channel counts (grey <-> RGB <-> RGBA; alpha 255 when added).
Image convert_channels(const Image& image, int channels);

}  // namespace mien
