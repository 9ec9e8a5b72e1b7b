// A large photo's first look (image_preview.h): the header alone, the JPEG decoded at
// 1/2, 1/4, 1/8 by libjpeg-turbo (sizes, and pixels close to the block means of the
// full decode), and decode_image's progress-reporting variant (same pixels, a rising
// fraction that ends at 1, a stop that is a FileError).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/decode_progress.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/image_preview.h"
#include "mien/paths.h"
#include "test_common.h"

using mien::Image;

namespace {

/// The mean of each d x d block of `full` (the last, partial blocks over what there is).
Image block_means(const Image& full, int d) {
  const int w = (full.width + d - 1) / d, h = (full.height + d - 1) / d;
  Image out(w, h, full.channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < full.channels; ++c) {
        double sum = 0;
        int n = 0;
        for (int yy = y * d; yy < std::min(full.height, y * d + d); ++yy)
          for (int xx = x * d; xx < std::min(full.width, x * d + d); ++xx, ++n) sum += full.at(xx, yy, c);
        out.at(x, y, c) = static_cast<std::uint8_t>(std::lround(sum / n));
      }
  return out;
}

double mean_abs_diff(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return sum / static_cast<double>(a.pixels.size());
}

/// Where the first `marker` segment (FF marker) of a JPEG starts, walking the segments
/// from the start (a raw search could land inside an EXIF or ICC segment's data).
std::size_t jpeg_segment(const std::string& jpeg, unsigned char marker) {
  std::size_t at = 2;  // after SOI
  while (at + 4 <= jpeg.size() && static_cast<unsigned char>(jpeg[at]) == 0xff) {
    if (static_cast<unsigned char>(jpeg[at + 1]) == marker) return at;
    at += 2 + (static_cast<std::size_t>(static_cast<unsigned char>(jpeg[at + 2])) << 8 |
               static_cast<unsigned char>(jpeg[at + 3]));
  }
  return std::string::npos;
}

}  // namespace

TEST_CASE("image preview: the header gives size, channels and format without decoding") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const std::string jpeg = mien::read_file(*data / "london" / "images" / "001_neutral.jpg");
  const mien::ImageInfo info = mien::read_image_info(jpeg, "001_neutral.jpg");
  CHECK(info.format == mien::ImageFormat::jpeg);
  CHECK(info.width == 675);
  CHECK(info.height == 675);
  CHECK(info.channels == 3);

  const auto dir = mien::test::temp_dir("image-preview-info");
  mien::save_png(dir / "grey.png", Image(37, 21, 2, 9));
  const mien::ImageInfo png = mien::read_image_info(mien::read_file(dir / "grey.png"), "grey.png");
  CHECK(png.format == mien::ImageFormat::png);
  CHECK(png.width == 37);
  CHECK(png.height == 21);
  CHECK(png.channels == 2);

  CHECK_THROWS_WITH_AS(mien::read_image_info("", "e.jpg"), "e.jpg: file is empty", mien::FileError);
  CHECK_THROWS_WITH_AS(mien::read_image_info("GIF89a....", "g.jpg"), "g.jpg: not a PNG or JPEG file", mien::FileError);
}

TEST_CASE("image preview: the scale is the smallest of 1, 2, 4, 8 that fits") {
  CHECK(mien::preview_denominator(8000, 8000, 1024) == 8);
  CHECK(mien::preview_denominator(4000, 3000, 1024) == 4);
  CHECK(mien::preview_denominator(2048, 100, 1024) == 2);
  CHECK(mien::preview_denominator(2049, 100, 1024) == 4);  // ceil(2049 / 2) = 1025
  CHECK(mien::preview_denominator(675, 675, 1024) == 1);
  CHECK(mien::preview_denominator(16000, 9000, 1024) == 8);  // even 1/8 (2000) is over: the smallest there is
}

TEST_CASE("image preview: a JPEG at 1/2, 1/4, 1/8 has the block sizes and the block means' look") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const std::string jpeg = mien::read_file(*data / "london" / "images" / "001_neutral.jpg");
  const Image full = mien::decode_image(jpeg, "001_neutral.jpg");
  for (int d : {2, 4, 8}) {
    CAPTURE(d);
    const Image preview = mien::decode_jpeg_scaled(jpeg, "001_neutral.jpg", d);
    CHECK(preview.width == (675 + d - 1) / d);  // 338, 169, 85: each pixel one d x d block
    CHECK(preview.height == (675 + d - 1) / d);
    CHECK(preview.channels == 3);
    // Not the same pixels (another inverse DCT, scaled in the DCT domain, chroma not
    // smoothed), but the same picture at the same place: measured 0.18 to 0.48 grey
    // levels mean absolute difference from the block means; the copy shifted by one
    // of its pixels is 4.8 to 8.3.
    const double diff = mean_abs_diff(preview, block_means(full, d));
    Image shifted = preview;  // the same copy one pixel to the left: what a wrong mapping would give
    for (int y = 0; y < shifted.height; ++y)
      for (int x = 0; x + 1 < shifted.width; ++x)
        for (int c = 0; c < 3; ++c) shifted.at(x, y, c) = preview.at(x + 1, y, c);
    MESSAGE("1/" << d << ": mean |preview - block means of the full decode| = " << diff << ", shifted by one pixel "
                 << mean_abs_diff(shifted, block_means(full, d)));
    CHECK(diff < 1.0);
  }
  const Image grey = mien::decode_jpeg_scaled(jpeg, "001_neutral.jpg", 8, 1);
  CHECK(grey.channels == 1);
  CHECK(grey.width == 85);
  const Image rgba = mien::decode_jpeg_scaled(jpeg, "001_neutral.jpg", 8, 4);
  CHECK(rgba.channels == 4);
  CHECK(rgba.at(40, 40, 3) == 255);
}

TEST_CASE("image preview: a PNG or a broken JPEG has no scaled decode (FileError naming the file)") {
  const auto dir = mien::test::temp_dir("image-preview-errors");
  mien::save_png(dir / "a.png", Image(8, 8, 3, 100));
  CHECK_THROWS_WITH_AS(mien::decode_jpeg_scaled(mien::read_file(dir / "a.png"), "a.png", 8),
                       "a.png: not a JPEG file (no scaled decode for PNG)", mien::FileError);
  // A real JPEG whose first scan asks for Huffman tables 3 (none is defined): its header
  // still reads (size, channels), but its scan cannot be decoded, at any scale.
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  std::string cut = mien::read_file(*data / "london" / "images" / "001_neutral.jpg");
  const std::size_t sos = jpeg_segment(cut, 0xda);  // FF DA, length (2), count (1), then id, tables
  REQUIRE(sos != std::string::npos);
  cut[sos + 6] = 0x33;  // the first component's DC and AC tables
  CHECK(mien::read_image_info(cut, "cut.jpg").width == 675);
  try {
    (void)mien::decode_jpeg_scaled(cut, "cut.jpg", 8);
    FAIL("a JPEG with a broken scan header decoded");
  } catch (const mien::FileError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(std::string(e.what()).rfind("cut.jpg: JPEG preview: corrupt JPEG (Huffman table 0x03 was not defined)", 0) == 0);
  }
  CHECK_THROWS_WITH_AS(mien::decode_image(cut, "cut.jpg"), "cut.jpg: corrupt JPEG (Huffman table 0x03 was not defined)",
                       mien::FileError);
}

TEST_CASE("image preview: decode_image with progress gives the same pixels, a rising fraction to 1, and stops") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const std::string jpeg = mien::read_file(*data / "london" / "images" / "002_smile.jpg");
  const auto [with, seen] = mien::test::decode_recording_progress(jpeg, "002_smile.jpg");
  CHECK(with == mien::decode_image(jpeg, "002_smile.jpg"));
  mien::test::check_rising_progress(seen, 32, 0.1);  // libjpeg reports its passes and rows

  int calls = 0;
  CHECK_THROWS_WITH_AS(mien::decode_image(jpeg, "002_smile.jpg", 0, [&](double) { return ++calls < 5; }),
                       "002_smile.jpg: decoding cancelled", mien::FileError);
  CHECK(calls == 5);  // no report after the stop

  const auto dir = mien::test::temp_dir("image-preview-progress");
  const Image rgba(50, 30, 4, 77);
  mien::save_png(dir / "p.png", rgba);
  CHECK(mien::decode_image(mien::read_file(dir / "p.png"), "p.png", 0, [](double) { return true; }) == rgba);
}
