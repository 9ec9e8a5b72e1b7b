// JPEG decoding by libjpeg-turbo (core/src/jpeg_decoder.h): the file that made Debian's
// stb_image abort is a FileError, progressive files decode like baseline ones with
// rising progress, a flood of scans is refused, and CMYK comes out as RGB.
#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <jpeglib.h>  // the test's own encoder, to make progressive and CMYK files

#include "core/decode_progress.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/image_preview.h"
#include "mien/paths.h"
#include "test_common.h"

using mien::Image;

namespace {

/// libjpeg's encoder, with its default error handler (exit on error: fine in a test
/// that only encodes pictures it made). `components` 3 (RGB in) or 4 (CMYK in).
std::string encode_jpeg(const Image& picture, bool progressive, int quality = 95) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr err{};
  cinfo.err = jpeg_std_error(&err);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = static_cast<JDIMENSION>(picture.width);
  cinfo.image_height = static_cast<JDIMENSION>(picture.height);
  cinfo.input_components = picture.channels;
  cinfo.in_color_space = picture.channels == 4 ? JCS_CMYK : JCS_RGB;
  jpeg_set_defaults(&cinfo);  // CMYK in: an Adobe marker, the inks stored as given
  jpeg_set_quality(&cinfo, quality, TRUE);
  if (progressive) jpeg_simple_progression(&cinfo);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(picture.row(static_cast<int>(cinfo.next_scanline)));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::string bytes(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return bytes;
}

Image gradient(int w, int h) {
  Image img(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<std::uint8_t>((x + y * (c + 1)) / 2);  // smooth, no wrap
  return img;
}

}  // namespace

TEST_CASE("jpeg: the file that made stb_image abort (a bad Huffman table) is a FileError naming it") {
  const auto path = mien::test::source_dir() / "tests" / "fuzz" / "crashes" / "jpeg" / "stb-huffman-assert.jpg";
  const std::string bytes = mien::read_file(path);
  CHECK(mien::read_image_info(bytes, "bad.jpg").width == 8);  // the header is fine
  CHECK_THROWS_WITH_AS(mien::decode_image(bytes, "bad.jpg"), doctest::Contains("bad.jpg: corrupt JPEG ("),
                       mien::FileError);
  CHECK_THROWS_WITH_AS(mien::decode_jpeg_scaled(bytes, "bad.jpg", 2), doctest::Contains("bad.jpg: JPEG preview: corrupt JPEG ("),
                       mien::FileError);
}

TEST_CASE("jpeg: a progressive file decodes to the baseline file's pixels, with progress through its scans") {
  const Image picture = gradient(96, 80);
  const std::string baseline = encode_jpeg(picture, false), progressive = encode_jpeg(picture, true);
  REQUIRE(baseline != progressive);
  // The same quantised coefficients, only entropy-coded differently: the same pixels.
  const Image from_baseline = mien::decode_image(baseline, "b.jpg");
  CHECK(mien::decode_image(progressive, "p.jpg") == from_baseline);
  CHECK(from_baseline.width == 96);
  CHECK(from_baseline.channels == 3);
  // Quality 95 on a smooth picture: within a few levels of what was encoded.
  int worst = 0;
  for (std::size_t i = 0; i < picture.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(picture.pixels[i]) - int(from_baseline.pixels[i])));
  CHECK(worst <= 12);

  const auto [with, seen] = mien::test::decode_recording_progress(progressive, "p.jpg");
  CHECK(with == from_baseline);
  mien::test::check_rising_progress(seen, 8, 0.2);
  // Reading the scans is the first half of the work: some reports come before any row.
  CHECK(std::count_if(seen.begin(), seen.end(), [](double f) { return f < 0.5; }) >= 3);

  // Grey from colour is the JPEG's own luma; 2 and 4 channels add an opaque alpha.
  const Image grey = mien::decode_image(progressive, "p.jpg", 1);
  CHECK(grey.channels == 1);
  const Image grey_alpha = mien::decode_image(progressive, "p.jpg", 2);
  CHECK(grey_alpha.channels == 2);
  CHECK(grey_alpha.at(5, 7, 0) == grey.at(5, 7, 0));
  CHECK(grey_alpha.at(5, 7, 1) == 255);
  const Image rgba = mien::decode_image(progressive, "p.jpg", 4);
  CHECK(rgba.at(9, 3, 2) == from_baseline.at(9, 3, 2));
  CHECK(rgba.at(9, 3, 3) == 255);
}

TEST_CASE("jpeg: more than 1000 scans is refused as corrupt, without decoding them all") {
  const std::string progressive = encode_jpeg(gradient(32, 32), true);
  const std::size_t last_scan = progressive.rfind("\xff\xda"), end = progressive.rfind("\xff\xd9");
  REQUIRE(last_scan != std::string::npos);
  REQUIRE(end > last_scan);
  const std::string scan = progressive.substr(last_scan, end - last_scan);
  std::string flood = progressive.substr(0, end);
  for (int i = 0; i < 1000; ++i) flood += scan;  // 1000 more refinement scans of the same bits
  flood += "\xff\xd9";
  CHECK_THROWS_WITH_AS(mien::decode_image(flood, "flood.jpg"), "flood.jpg: corrupt JPEG (more than 1000 scans)",
                       mien::FileError);
  // A few repeated scans are only a bogus progression (a warning): still a picture.
  std::string few = progressive.substr(0, end) + scan + scan + "\xff\xd9";
  CHECK(mien::decode_image(few, "few.jpg").width == 32);
}

TEST_CASE("jpeg: CMYK with Adobe's inverted inks comes out as RGB") {
  // Inverted inks (255 = no ink, as Photoshop writes them, which the Adobe marker says):
  // left half no ink at all (white), right half full magenta ink (R = B = 255, G = 0).
  Image cmyk(32, 16, 4, 255);
  for (int y = 0; y < 16; ++y)
    for (int x = 16; x < 32; ++x) cmyk.at(x, y, 1) = 0;
  const std::string bytes = encode_jpeg(cmyk, false, 100);
  const mien::ImageInfo info = mien::read_image_info(bytes, "cmyk.jpg");
  CHECK(info.channels == 3);
  const Image rgb = mien::decode_image(bytes, "cmyk.jpg");
  REQUIRE(rgb.channels == 3);
  CHECK(rgb.width == 32);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(int(rgb.at(4, 8, c)) - 255) <= 2);
  CHECK(std::abs(int(rgb.at(28, 8, 0)) - 255) <= 2);
  CHECK(int(rgb.at(28, 8, 1)) <= 2);
  CHECK(std::abs(int(rgb.at(28, 8, 2)) - 255) <= 2);
  CHECK(mien::decode_image(bytes, "cmyk.jpg", 1).channels == 1);
  CHECK(mien::decode_jpeg_scaled(bytes, "cmyk.jpg", 2).width == 16);
}
