#include "mien/image_preview.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

#include "mien/assert.h"
#include "mien/error.h"

namespace mien {
namespace {

// libjpeg reports errors through error_exit, which by default calls exit(). Ours jumps
// back to decode() with the message; the only frames it skips are libjpeg's own (C, no
// destructors), and decode() returns at once after the jump.
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void error_exit(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

void no_output(j_common_ptr) {}  // warnings (e.g. "premature end of data") are not printed

/// Fills `out` (allocated here once the scaled size is known). False with `err.message`
/// on a libjpeg error.
bool decode(const std::string& bytes, int denominator, int channels, ErrorManager& err, Image& out) {
  jpeg_decompress_struct cinfo{};
  cinfo.err = jpeg_std_error(&err.pub);
  err.pub.error_exit = error_exit;
  err.pub.output_message = no_output;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
    std::snprintf(err.message, sizeof err.message, "a CMYK JPEG has no scaled preview here");
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  const int c = channels != 0 ? channels : (cinfo.num_components == 1 ? 1 : 3);
  cinfo.out_color_space = c == 1 ? JCS_GRAYSCALE : (c == 4 ? JCS_EXT_RGBA : JCS_RGB);
  cinfo.scale_num = 1;
  cinfo.scale_denom = static_cast<unsigned>(denominator);
  // A preview: the fast integer inverse DCT and no fancy upsampling of the colour.
  cinfo.dct_method = JDCT_IFAST;
  cinfo.do_fancy_upsampling = FALSE;
  jpeg_start_decompress(&cinfo);
  out = Image(static_cast<int>(cinfo.output_width), static_cast<int>(cinfo.output_height), c);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out.row(static_cast<int>(cinfo.output_scanline));
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

}  // namespace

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
  ErrorManager err{};
  Image out;
  if (!decode(bytes, denominator, channels, err, out)) throw FileError(name, std::string("JPEG preview: ") + err.message);
  return out;
}

}  // namespace mien
