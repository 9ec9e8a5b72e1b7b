#pragma once
// 8-bit images and their I/O: PNG in by libpng, JPEG in by libjpeg-turbo (not
// stb_image: core/src/jpeg_decoder.h says why), PNG out by stb_image_write.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mien {

/// Row-major, top row first, interleaved channels (1 = grey, 2 = grey + alpha, 3 = RGB,
/// 4 = RGBA; load_image with channels 0 may return 2 for a grey+alpha PNG).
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

/// Loads PNG or JPEG (recognised by their magic bytes, not the extension). `channels` 0
/// keeps the file's own count, 1-4 converts. FileError "<path>: <problem>" for a missing
/// or empty file, another format, an unreadable/truncated/corrupt image (a JPEG must
/// end with its end-of-image marker), or a header that claims a side above
/// kMaxImageSide (checked before any pixel memory is allocated).
Image load_image(const std::filesystem::path& path, int channels = 0);
/// load_image's decoder on bytes in memory (load_image reads the file and calls it);
/// `name` is the file named in messages.
Image decode_image(const std::string& bytes, const std::string& name, int channels = 0);

/// Told the fraction (0..1) done so far; returns false to stop the decode.
using DecodeProgress = std::function<bool(double fraction_done)>;
/// decode_image (the same decoder, the same pixels) that reports its progress about
/// every 1/64 and at the end (1). For a JPEG the fraction is of libjpeg's passes over
/// the picture (one for a baseline JPEG; reading the scans, then the output, for a
/// progressive one); for a PNG, of its rows read (each row once per Adam7 pass for an
/// interlaced one). Either way it follows the work. When `progress` returns false
/// FileError "<name>: decoding cancelled" is thrown at once.
Image decode_image(const std::string& bytes, const std::string& name, int channels, const DecodeProgress& progress);

/// Writes a PNG atomically (temporary file beside it, fsync, rename): on failure the
/// previous file is untouched and FileError names the path. Refuses an empty image or
/// one whose pixel count does not match width x height x channels. The file carries
/// mien's output mark (output_mark.h).
void save_png(const std::filesystem::path& path, const Image& image);

/// Converts between channel counts (grey <-> RGB <-> RGBA; alpha 255 when added; colour
/// to grey by BT.601 luma (77 R + 150 G + 29 B) >> 8, as stb_image does on loading a
/// colour PNG as grey; a colour JPEG loaded as grey is its own luma channel, Y).
Image convert_channels(const Image& image, int channels);

}  // namespace mien
