#pragma once
// A very large photo's first look, before its full decode: the header (size, kind) and,
// for a JPEG, a copy decoded at 1/2, 1/4 or 1/8 of each side by libjpeg-turbo's DCT
// scaling. That decoder runs the inverse DCT on only the low-frequency coefficients of
// each 8x8 block: on a 64-megapixel JPEG (30 MB, bench/core_image.cpp) the 1/8 copy
// takes 0.27 s here and the full decode (load_image, the same library) 1.1 s; stb_image,
// which decoded JPEGs before, took 4-6 s. The copy is for showing while the full photo
// loads: its fast inverse DCT and plain colour upsampling differ from load_image's by
// a few grey levels; anything saved or exported uses load_image's.
//
// PNG has no such shortcut: its rows are one deflate stream and each row's filter
// depends on the row above, so a PNG is decoded in full whatever is kept of it.

#include <string>

#include "mien/image.h"

namespace mien {

enum class ImageFormat { png, jpeg };

struct ImageInfo {
  ImageFormat format = ImageFormat::jpeg;
  int width = 0;
  int height = 0;
  int channels = 0;  ///< the file's own count (what load_image with channels 0 returns)
};

/// The header only (no pixels): FileError "<name>: <problem>" as decode_image for an
/// empty file, another format, an unreadable header or a side above kMaxImageSide.
ImageInfo read_image_info(const std::string& bytes, const std::string& name);

/// The scale 1/d (d one of 1, 2, 4, 8) that brings the longer side of a width x height
/// photo to at most `max_side`, or 8 when even 1/8 does not.
int preview_denominator(int width, int height, int max_side);

/// A JPEG decoded at 1/`denominator` of each side (1, 2, 4 or 8): ceil(width / d) x
/// ceil(height / d) pixels, output pixel (x, y) covering the photo's pixels [d x, d x + d)
/// x [d y, d y + d) (the last column and row may cover fewer). `channels` 0 keeps the
/// file's count (1 grey, 3 colour), 1 or 3 converts. FileError naming `name` for a file
/// that is not a JPEG or is corrupt.
Image decode_jpeg_scaled(const std::string& bytes, const std::string& name, int denominator, int channels = 0);

}  // namespace mien
