#pragma once
// Very large photos (an 8000x8000 scan is 190 MB as RGB) are shown from a reduced copy:
// uploading and drawing the full one would stall the window for seconds, and a screen
// never shows more than a few thousand pixels of it anyway. Points, saves and exports
// stay in the full photo's pixels; only what is drawn uses the copy.

#include <filesystem>

#include "mien/image.h"

namespace mien::gui {

/// Photos whose longer side is above this are shown from a reduced copy.
inline constexpr int kDisplayMaxSide = 2048;

/// While a large JPEG loads, it is shown decoded at 1/2, 1/4 or 1/8, the first whose
/// longer side is at most this (mien/image_preview.h): 1000x1000 for 8000x8000.
inline constexpr int kPreviewMaxSide = 1024;

/// Photo files this big (bytes) are opened on a worker thread: a JPEG of 1 MB is
/// typically 10+ megapixels, a second or more to decode here.
inline constexpr unsigned long long kLargePhotoBytes = 1'000'000;
bool is_large_photo_file(const std::filesystem::path& photo);

/// `image` shrunk by the smallest whole factor that brings its longer side to at most
/// `max_side` (each output pixel the mean of a factor x factor block, rounded), or an
/// empty Image when it fits already. Same channel count.
Image reduced_copy(const Image& image, int max_side = kDisplayMaxSide);

/// The size reduced_copy gives a width x height photo (the photo's own when it fits):
/// known from the header, before the pixels are decoded.
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize reduced_size(int width, int height, int max_side = kDisplayMaxSide);

}  // namespace mien::gui
