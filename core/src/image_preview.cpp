#include "mien/image_preview.h"

#include <algorithm>

#include "jpeg_decoder.h"
#include "mien/assert.h"
#include "mien/error.h"

namespace mien {

int preview_denominator(int width, int height, int max_side) {
  const int longer = std::max(width, height);
  for (int d : {1, 2, 4, 8})
    if ((longer + d - 1) / d <= max_side) return d;
  return 8;
}

Image decode_jpeg_scaled(const std::string& bytes, const std::string& name, int denominator, int channels) {
  MIEN_ASSERT(denominator == 1 || denominator == 2 || denominator == 4 || denominator == 8,
              "decode_jpeg_scaled: denominator 1, 2, 4 or 8");
  MIEN_ASSERT(channels == 0 || channels == 1 || channels == 3 || channels == 4, "decode_jpeg_scaled: channels 0, 1, 3 or 4");
  const ImageInfo info = read_image_info(bytes, name);  // the size limit and the format, as load_image
  if (info.format != ImageFormat::jpeg) throw FileError(name, "not a JPEG file (no scaled decode for PNG)");
  jpeg::DecodeOptions options;
  options.denominator = denominator;
  options.preview = true;  // a first look: the fast inverse DCT, plain colour upsampling
  options.channels = channels;
  options.error_prefix = "JPEG preview: ";
  return jpeg::decode(bytes, name, options);
}

}  // namespace mien
