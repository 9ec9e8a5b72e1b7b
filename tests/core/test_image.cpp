// Image I/O: exact PNG round trips per channel count, channel conversion, atomic saves,
// and refusal of missing, corrupt, truncated and absurdly large images.
#include <array>
#include <fstream>
#include <random>

#include <stb/stb_image_write.h>  // declarations only: libstb carries the code

#include "mien/error.h"
#include "mien/image.h"
#include "mien/output_mark.h"
#include "mien/paths.h"
#include "test_common.h"

using mien::Image;
namespace fs = std::filesystem;

namespace {

void write_bytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

Image random_image(int w, int h, int c, unsigned seed) {
  std::mt19937 rng(seed);
  Image img(w, h, c);
  for (auto& v : img.pixels) v = static_cast<std::uint8_t>(rng() & 0xff);
  return img;
}

/// A smooth RGB picture (JPEG-friendly), encoded by stb at quality 90.
std::string jpeg_bytes(int w, int h) {
  Image img(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<std::uint8_t>((x * 3 + y * (c + 1)) & 0xff);
  std::string out;
  stbi_write_jpg_to_func(
      [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), static_cast<std::size_t>(size)); },
      &out, w, h, 3, img.pixels.data(), 90);
  return out;
}


std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(mien::png_chunk_crc(type + data));
}

/// A well-formed PNG header (signature, IHDR with a valid CRC, RGB 8-bit) for a
/// picture of w x h, followed by an empty IDAT and IEND: no pixel data at all.
std::string png_header_only(std::uint32_t w, std::uint32_t h) {
  const std::string ihdr = be32(w) + be32(h) + std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", "") + png_chunk("IEND", "");
}

}  // namespace

TEST_CASE("image: PNG round trip is exact for grey, grey+alpha, RGB and RGBA") {
  const auto dir = mien::test::temp_dir("image-roundtrip");
  for (int c : {1, 2, 3, 4}) {
    INFO(c, " channels");
    const Image img = random_image(37, 23, c, static_cast<unsigned>(c));
    const fs::path p = dir / (std::to_string(c) + "-channels.png");
    mien::save_png(p, img);
    const Image back = mien::load_image(p);
    CHECK(back.width == 37);
    CHECK(back.height == 23);
    CHECK(back.channels == c);
    CHECK(back == img);
    // Asking stb for a channel count converts exactly like convert_channels.
    for (int want : {1, 2, 3, 4}) {
      INFO("loaded as ", want);
      CHECK(mien::load_image(p, want) == mien::convert_channels(img, want));
    }
  }
}

TEST_CASE("image: channel conversion replicates grey, drops or adds alpha, weights luma") {
  Image rgba(2, 1, 4);
  const std::array<std::uint8_t, 8> px = {255, 0, 0, 10, 10, 200, 30, 255};
  std::copy(px.begin(), px.end(), rgba.pixels.begin());
  const Image rgb = mien::convert_channels(rgba, 3);
  CHECK(rgb.pixels == std::vector<std::uint8_t>{255, 0, 0, 10, 200, 30});
  const Image grey = mien::convert_channels(rgb, 1);
  // BT.601 in 8-bit fixed point, truncated like stb_image: (77 r + 150 g + 29 b) >> 8.
  CHECK(grey.pixels == std::vector<std::uint8_t>{76, (77 * 10 + 150 * 200 + 29 * 30) >> 8});
  const Image back = mien::convert_channels(grey, 4);
  CHECK(back.pixels == std::vector<std::uint8_t>{76, 76, 76, 255, grey.pixels[1], grey.pixels[1], grey.pixels[1], 255});
  CHECK(mien::convert_channels(rgba, 2).pixels == std::vector<std::uint8_t>{76, 10, grey.pixels[1], 255});
}

TEST_CASE("image: a JPEG we made loads with its size and channels") {
  const auto dir = mien::test::temp_dir("image-jpeg");
  write_bytes(dir / "made.jpg", jpeg_bytes(64, 48));
  const Image made = mien::load_image(dir / "made.jpg");
  CHECK(made.width == 64);
  CHECK(made.height == 48);
  CHECK(made.channels == 3);
  CHECK(mien::load_image(dir / "made.jpg", 1).channels == 1);
}

TEST_CASE("image: a real London photo loads as 675 x 675 RGB") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const Image london = mien::load_image(*data / "london" / "images" / "001_neutral.jpg");
  CHECK(london.width == 675);
  CHECK(london.height == 675);
  CHECK(london.channels == 3);
}

TEST_CASE("image: missing, empty, corrupt and truncated files are FileErrors") {
  const auto dir = mien::test::temp_dir("image-bad");
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "missing.png"), doctest::Contains("missing.png: cannot open"),
                       mien::FileError);
  write_bytes(dir / "empty.png", "");
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "empty.png"), doctest::Contains("empty.png: file is empty"),
                       mien::FileError);
  write_bytes(dir / "text.png", "this is not an image at all");
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "text.png"), doctest::Contains("not a PNG or JPEG"), mien::FileError);

  // A real PNG with its compressed data overwritten: the header is fine, the pixels not.
  mien::save_png(dir / "good.png", random_image(64, 64, 3, 9));
  std::string png = mien::read_file(dir / "good.png");
  std::string corrupt = png;
  for (std::size_t i = 60; i < corrupt.size() - 20; ++i) corrupt[i] = static_cast<char>(0x5a ^ i);
  write_bytes(dir / "corrupt.png", corrupt);
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "corrupt.png"), doctest::Contains("corrupt.png: "), mien::FileError);
  // Cut PNGs: mid-IDAT, and just before IEND.
  for (std::size_t cut : {png.size() / 2, png.size() - 12, std::size_t{20}}) {
    INFO("PNG cut at ", cut, " of ", png.size());
    write_bytes(dir / "cut.png", png.substr(0, cut));
    CHECK_THROWS_AS(mien::load_image(dir / "cut.png"), mien::FileError);
  }

  // Cut JPEGs. stb_image alone would decode these as half-grey pictures.
  const std::string jpg = jpeg_bytes(96, 96);
  for (std::size_t cut : {jpg.size() / 2, jpg.size() - 2, std::size_t{100}}) {
    INFO("JPEG cut at ", cut, " of ", jpg.size());
    write_bytes(dir / "cut.jpg", jpg.substr(0, cut));
    CHECK_THROWS_AS(mien::load_image(dir / "cut.jpg"), mien::FileError);
  }
  write_bytes(dir / "cut.jpg", jpg.substr(0, jpg.size() / 2));
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "cut.jpg"), doctest::Contains("truncated JPEG"), mien::FileError);
}

TEST_CASE("image: a PNG whose pixel data fail their CRC is refused, naming the chunk") {
  const auto dir = mien::test::temp_dir("image-crc");
  const mien::Image picture = random_image(32, 32, 3, 4);
  mien::save_png(dir / "good.png", picture);
  const std::string png = mien::read_file(dir / "good.png");
  const auto idat = png.find("IDAT");
  REQUIRE(idat != std::string::npos);
  // (Chunk 0 is IHDR, 1 mien's output mark, output_mark.h.)
  // One bit flipped in the compressed pixels, the chunk structure left whole: stb_image
  // alone decodes some such files into a wrong picture without complaint.
  std::string damaged = png;
  damaged[idat + 4 + 10] = static_cast<char>(damaged[idat + 4 + 10] ^ 0x01);
  write_bytes(dir / "damaged.png", damaged);
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "damaged.png"),
                       doctest::Contains("damaged.png: corrupt PNG: chunk 2 (IDAT) fails its CRC check"), mien::FileError);
  // Control: the undamaged file loads and round-trips exactly.
  CHECK(mien::load_image(dir / "good.png").pixels == picture.pixels);
}

TEST_CASE("image: a real London JPEG cut short is a FileError") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto dir = mien::test::temp_dir("image-bad-real");
  const std::string real = mien::read_file(*data / "london" / "images" / "002_smile.jpg");
  write_bytes(dir / "real-cut.jpg", real.substr(0, real.size() * 2 / 3));
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "real-cut.jpg"), doctest::Contains("truncated JPEG"), mien::FileError);
}

TEST_CASE("image: a header claiming 100000 x 100000 pixels is refused before decoding") {
  const auto dir = mien::test::temp_dir("image-huge");
  // The header is valid (its CRC too), the file holds no pixel data: the message
  // proves the size check ran on the header (the decoder would fail differently).
  write_bytes(dir / "huge.png", png_header_only(100000, 100000));
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "huge.png"),
                       doctest::Contains("huge.png: image header claims 100000 x 100000 pixels; the limit is 16384"),
                       mien::FileError);
  write_bytes(dir / "wide.png", png_header_only(mien::kMaxImageSide + 1, 1));
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "wide.png"), doctest::Contains("claims 16385 x 1"), mien::FileError);
  // Control: the same construction at a sane size gets past the header check.
  write_bytes(dir / "small.png", png_header_only(4, 4));
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "small.png"), doctest::Contains("small.png: corrupt PNG ("), mien::FileError);

  // JPEG: patch the frame header (SOF0: FF C0, length, precision, height, width).
  std::string jpg = jpeg_bytes(16, 16);
  const auto sof = jpg.find("\xff\xc0");
  REQUIRE(sof != std::string::npos);
  jpg[sof + 5] = jpg[sof + 7] = static_cast<char>(60000 >> 8);
  jpg[sof + 6] = jpg[sof + 8] = static_cast<char>(60000 & 0xff);
  write_bytes(dir / "huge.jpg", jpg);
  CHECK_THROWS_WITH_AS(mien::load_image(dir / "huge.jpg"), doctest::Contains("claims 60000 x 60000"), mien::FileError);
}

TEST_CASE("image: save_png is atomic, a failed save leaves the last good file") {
  const auto dir = mien::test::temp_dir("image-atomic");
  const Image first = random_image(8, 8, 3, 1);
  mien::save_png(dir / "out.png", first);
  const std::string good = mien::read_file(dir / "out.png");

  Image broken = random_image(8, 8, 3, 2);
  broken.pixels.resize(10);  // inconsistent with 8 x 8 x 3
  CHECK_THROWS_WITH_AS(mien::save_png(dir / "out.png", broken), doctest::Contains("out.png: cannot save"),
                       mien::FileError);
  CHECK_THROWS_AS(mien::save_png(dir / "out.png", Image()), mien::FileError);
  CHECK(mien::read_file(dir / "out.png") == good);

  // The rename itself fails (target is a non-empty directory): the temporary is removed.
  fs::create_directories(dir / "taken.png" / "inside");
  CHECK_THROWS_WITH_AS(mien::save_png(dir / "taken.png", first), doctest::Contains("taken.png: cannot rename"),
                       mien::FileError);
  CHECK_THROWS_WITH_AS(mien::save_png(dir / "no" / "such" / "dir.png", first), doctest::Contains("cannot create"),
                       mien::FileError);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 2);  // out.png and taken.png: no temporaries left behind

  mien::save_png(dir / "out.png", random_image(8, 8, 3, 3));
  CHECK(mien::read_file(dir / "out.png") != good);
  CHECK(mien::load_image(dir / "out.png") == random_image(8, 8, 3, 3));
}
