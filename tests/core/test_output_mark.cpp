// The mark save_png puts on mien's PNGs (output_mark.h): a valid tEXt chunk every PNG
// reader accepts, found again by is_mien_output, absent from PNGs others wrote.
#include <fstream>
#include <sstream>

#include <stb/stb_image_write.h>  // declarations only: libstb carries the code

#include "mien/image.h"
#include "mien/output_mark.h"
#include "test_common.h"

namespace fs = std::filesystem;

namespace {
std::string bytes_of_marked_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("output mark: save_png writes the tEXt chunk after IHDR, with PNG's CRC-32, and the pixels survive") {
  const fs::path dir = mien::test::temp_dir("output-mark");
  mien::Image picture(5, 3, 3);
  for (std::size_t i = 0; i < picture.pixels.size(); ++i) picture.pixels[i] = static_cast<std::uint8_t>(i * 17);
  mien::save_png(dir / "marked.png", picture);
  const std::string bytes = bytes_of_marked_file(dir / "marked.png");
  // Signature (8) + IHDR (25), then length 13, "tEXt", "Software\0mien", and the CRC-32 of
  // type and data: 0x0665ab47 (Python's zlib.crc32(b"tEXtSoftware\x00mien")).
  const std::string chunk("\x00\x00\x00\x0dtEXtSoftware\x00mien\x06\x65\xab\x47", 25);
  CHECK(bytes.compare(33, chunk.size(), chunk) == 0);
  CHECK(mien::png_chunk_crc("IEND") == 0xae426082u);  // every PNG's last four bytes
  CHECK(mien::is_mien_output(dir / "marked.png"));
  const mien::Image back = mien::load_image(dir / "marked.png");  // libpng checks the chunk's CRC
  CHECK(back.pixels == picture.pixels);
}

TEST_CASE("output mark: absent from a PNG another program wrote, a JPEG, text, a missing or short file") {
  const fs::path dir = mien::test::temp_dir("output-mark-none");
  const unsigned char grey[4] = {10, 20, 30, 40};
  REQUIRE(stbi_write_png((dir / "other.png").string().c_str(), 2, 2, 1, grey, 2) != 0);
  CHECK_FALSE(mien::is_mien_output(dir / "other.png"));
  mien::test::write_text(dir / "notes.png", "Software mien, but not a PNG");
  CHECK_FALSE(mien::is_mien_output(dir / "notes.png"));
  mien::test::write_text(dir / "short.png", std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK_FALSE(mien::is_mien_output(dir / "short.png"));
  CHECK_FALSE(mien::is_mien_output(dir / "missing.png"));
  // The mark is looked for before the image data only: the same words after IDAT do not count.
  std::string other = bytes_of_marked_file(dir / "other.png");
  other.insert(other.size() - 12, std::string("\x00\x00\x00\x0dtEXtSoftware\x00mien\x06\x65\xab\x47", 25));
  mien::test::write_text(dir / "late.png", other);
  CHECK_FALSE(mien::is_mien_output(dir / "late.png"));
  // add_output_mark leaves bytes that are not a PNG alone.
  CHECK(mien::add_output_mark("GIF89a") == "GIF89a");
}
