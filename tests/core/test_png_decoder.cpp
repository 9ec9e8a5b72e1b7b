// PNG reading by libpng (core/src/png_decoder.h): the kinds of PNG stb_image_write never
// makes (16 bits, palettes with transparency, 1-bit grey, Adam7 interlacing) come out
// as 8-bit pixels with the file's own channels, and interlaced progress follows the rows.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <png.h>  // the test's own encoder

#include "core/decode_progress.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/image_preview.h"
#include "test_common.h"

using mien::Image;

namespace {

struct PngSpec {
  int width = 0, height = 0;
  int color_type = PNG_COLOR_TYPE_RGB;
  int bit_depth = 8;
  bool interlaced = false;
  std::vector<png_color> palette;
  std::vector<png_byte> palette_alpha;  // tRNS for a palette
  std::vector<std::vector<png_byte>> rows;  // packed as the bit depth and colour type say
};

void append(png_structp png, png_bytep data, std::size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

/// libpng's encoder with its default error handling (abort on error: fine in a test
/// that only encodes pictures it made).
std::string encode_png(const PngSpec& spec) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, append, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(spec.width), static_cast<png_uint_32>(spec.height), spec.bit_depth,
               spec.color_type, spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty())
    png_set_PLTE(png, info, spec.palette.data(), static_cast<int>(spec.palette.size()));
  if (!spec.palette_alpha.empty())
    png_set_tRNS(png, info, spec.palette_alpha.data(), static_cast<int>(spec.palette_alpha.size()), nullptr);
  png_write_info(png, info);
  std::vector<png_bytep> rows;
  for (const auto& row : spec.rows) rows.push_back(const_cast<png_bytep>(row.data()));
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

TEST_CASE("png: 16-bit RGB keeps each sample's high byte") {
  PngSpec spec;
  spec.width = 3;
  spec.height = 2;
  spec.bit_depth = 16;
  for (int y = 0; y < 2; ++y) {
    std::vector<png_byte> row;
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) {
        const int high = 40 * x + 10 * c + 100 * y, low = 255 - high;  // a low byte that must not round
        row.push_back(static_cast<png_byte>(high));
        row.push_back(static_cast<png_byte>(low));
      }
    spec.rows.push_back(row);
  }
  const Image image = mien::decode_image(encode_png(spec), "deep.png");
  REQUIRE(image.channels == 3);
  CHECK(image.width == 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) CHECK(int(image.at(x, y, c)) == 40 * x + 10 * c + 100 * y);
}

TEST_CASE("png: a palette with transparency becomes RGBA, 1-bit grey becomes 0 and 255") {
  PngSpec spec;
  spec.width = 4;
  spec.height = 1;
  spec.color_type = PNG_COLOR_TYPE_PALETTE;
  spec.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
  spec.palette_alpha = {255, 128, 0};  // the fourth entry is opaque
  spec.rows = {{0, 1, 2, 3}};
  const std::string bytes = encode_png(spec);
  CHECK(mien::read_image_info(bytes, "pal.png").channels == 4);
  const Image rgba = mien::decode_image(bytes, "pal.png");
  REQUIRE(rgba.channels == 4);
  const std::vector<std::uint8_t> expected{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 10, 20, 30, 255};
  CHECK(rgba.pixels == expected);
  CHECK(mien::decode_image(bytes, "pal.png", 3).pixels ==
        std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30});

  PngSpec bits;
  bits.width = 10;
  bits.height = 1;
  bits.color_type = PNG_COLOR_TYPE_GRAY;
  bits.bit_depth = 1;
  bits.rows = {{0b10110000, 0b01000000}};  // 1 0 1 1 0 0 0 0, 0 1
  const Image grey = mien::decode_image(encode_png(bits), "bits.png");
  REQUIRE(grey.channels == 1);
  CHECK(grey.pixels == std::vector<std::uint8_t>{255, 0, 255, 255, 0, 0, 0, 0, 0, 255});
}

TEST_CASE("png: an interlaced file decodes to the plain file's pixels, progress rising through the passes") {
  const int w = 37, h = 29;  // not multiples of 8: every Adam7 pass has a ragged edge
  PngSpec plain;
  plain.width = w;
  plain.height = h;
  plain.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  for (int y = 0; y < h; ++y) {
    std::vector<png_byte> row;
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) row.push_back(static_cast<png_byte>((x * 7 + y * 13 + c * 50) & 0xff));
    plain.rows.push_back(row);
  }
  PngSpec interlaced = plain;
  interlaced.interlaced = true;
  const std::string plain_bytes = encode_png(plain), interlaced_bytes = encode_png(interlaced);
  REQUIRE(plain_bytes != interlaced_bytes);
  const Image expected = mien::decode_image(plain_bytes, "plain.png");
  CHECK(expected.at(5, 3, 2) == static_cast<std::uint8_t>((5 * 7 + 3 * 13 + 100) & 0xff));
  const auto [got, seen] = mien::test::decode_recording_progress(interlaced_bytes, "adam7.png");
  CHECK(got == expected);
  mien::test::check_rising_progress(seen, 32, 0.05);

  int calls = 0;
  CHECK_THROWS_WITH_AS(mien::decode_image(interlaced_bytes, "adam7.png", 0, [&](double) { return ++calls < 3; }),
                       "adam7.png: decoding cancelled", mien::FileError);
  CHECK(calls == 3);
}

TEST_CASE("png: pixel data that inflate to too little is a FileError naming the file") {
  PngSpec spec;
  spec.width = 64;
  spec.height = 64;
  spec.color_type = PNG_COLOR_TYPE_GRAY;
  spec.rows.assign(64, std::vector<png_byte>(64, 7));
  const std::string whole = encode_png(spec);
  // A second, valid PNG of one row is spliced in as the pixel data: every chunk and CRC
  // is whole, the IDAT stream is a valid zlib stream, and it ends 63 rows too soon.
  PngSpec one_row = spec;
  one_row.height = 1;
  one_row.rows.resize(1);
  const std::string short_file = encode_png(one_row);
  const auto idat_of = [](const std::string& png) {
    const std::size_t at = png.find("IDAT") - 4;
    const std::size_t end = png.find("IEND") - 4;
    return std::pair{at, end};
  };
  const auto [a0, a1] = idat_of(whole);
  const auto [b0, b1] = idat_of(short_file);
  const std::string spliced = whole.substr(0, a0) + short_file.substr(b0, b1 - b0) + whole.substr(a1);
  try {
    (void)mien::decode_image(spliced, "short.png");
    FAIL("a PNG with 1 row of data for 64 decoded");
  } catch (const mien::FileError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.rfind("short.png: corrupt PNG (", 0) == 0);
  }
}
