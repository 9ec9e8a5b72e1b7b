#include "mien/image.h"
#include "mien/image_preview.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <limits>
#include <string>

#include <stb_image_write.h>

#include "mien/error.h"
#include "mien/output_mark.h"
#include "mien/paths.h"
#include "mien/assert.h"
#include "jpeg_decoder.h"
#include "png_decoder.h"

namespace mien {
namespace {

bool starts_with(const std::string& bytes, const unsigned char* magic, std::size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

bool is_png(const std::string& bytes) {
  static const unsigned char magic[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return starts_with(bytes, magic, sizeof magic);
}

bool is_jpeg(const std::string& bytes) {
  static const unsigned char magic[] = {0xff, 0xd8, 0xff};
  return starts_with(bytes, magic, sizeof magic);
}

// A cut JPEG should fail with a message that says so. libjpeg pads missing scan data
// and only warns ("premature end of data segment"), and the picture's lower part comes
// out grey. So we check ourselves, up front: a whole JPEG has
// an end-of-image marker (FF D9) after its last start-of-scan (FF DA). Inside scan data
// FF is always followed by 00 or a restart marker, so a raw byte search is safe; an
// embedded EXIF thumbnail has its own FF D9, but it comes before the main scans.
bool jpeg_is_complete(const std::string& bytes) {
  std::size_t last_sos = std::string::npos, last_eoi = std::string::npos;
  for (std::size_t i = 0; i + 1 < bytes.size(); ++i) {
    if (static_cast<unsigned char>(bytes[i]) != 0xff) continue;
    const auto m = static_cast<unsigned char>(bytes[i + 1]);
    if (m == 0xda) last_sos = i;
    if (m == 0xd9) last_eoi = i;
  }
  return last_sos != std::string::npos && last_eoi != std::string::npos && last_eoi > last_sos;
}

std::uint32_t read_be32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// A PNG's size sits at a fixed place (the IHDR chunk must come first). We read it
// ourselves, before libpng, so that an absurd size gets the same message as a JPEG's.
bool png_header_size(const std::string& bytes, std::uint32_t& w, std::uint32_t& h) {
  if (bytes.size() < 24 || bytes.compare(12, 4, "IHDR") != 0) return false;
  w = read_be32(bytes, 16);
  h = read_be32(bytes, 20);
  return true;
}

// Every chunk's CRC-32 (over its type and data, as the PNG specification defines it) is
// checked here, before decoding, so that a damaged file (a bad sector, a cut download
// patched up) is refused with the chunk named; a chunk that runs past the end is a
// truncated file. (libpng checks the CRCs too, but drops a bad ancillary chunk with a
// warning; stb_image, which decoded PNGs before, checked none.)
std::uint32_t crc32_update(std::uint32_t crc, const unsigned char* data, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return crc;
}

/// Empty when every chunk up to IEND is whole and its CRC matches; else the problem.
std::string png_chunk_problem(const std::string& bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = 8;  // after the signature
  for (int index = 0;; ++index) {
    if (at + 8 > bytes.size()) return "truncated PNG (no IEND chunk)";
    const std::uint64_t length = read_be32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (length > 0x7fffffffu || at + 12 + length > bytes.size())
      return "truncated PNG (chunk " + std::to_string(index) + " runs past the end of the file)";
    const std::uint32_t stored = read_be32(bytes, at + 8 + static_cast<std::size_t>(length));
    const std::uint32_t crc =
        crc32_update(0xffffffffu, data + at + 4, static_cast<std::size_t>(length) + 4) ^ 0xffffffffu;
    if (crc != stored)
      return "corrupt PNG: chunk " + std::to_string(index) + " (" +
             (std::all_of(type.begin(), type.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); })
                  ? type
                  : std::string("?")) +
             ") fails its CRC check (damaged data)";
    at += 12 + static_cast<std::size_t>(length);
    if (type == "IEND") return {};
  }
}

std::string size_problem(std::uint64_t w, std::uint64_t h) {
  return "image header claims " + std::to_string(w) + " x " + std::to_string(h) + " pixels; the limit is " +
         std::to_string(kMaxImageSide) + " per side";
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

Image::Image(int w, int h, int c, std::uint8_t fill)
    : width(w), height(h), channels(c),
      pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c), fill) {
  MIEN_ASSERT(w >= 0 && h >= 0 && c >= 1 && c <= 4, "Image: size and 1 to 4 channels");
}

Image load_image(const std::filesystem::path& path, int channels) {
  MIEN_ASSERT(channels >= 0 && channels <= 4, "load_image: channels 0 (the file's) to 4");
  return decode_image(read_file(path), path.string(), channels);
}

namespace {

struct HeaderChecked {
  bool png = false;
  int width = 0, height = 0, channels = 0;
};

/// Everything decode_image checks before it decodes (the header, the size limit, a cut
/// JPEG, PNG checksums): FileError naming `where` for the first problem.
HeaderChecked check_before_decoding(const std::string& bytes, const std::string& where, bool whole_file) {
  if (bytes.empty()) throw FileError(where, "file is empty");
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw FileError(where, "file is too large");
  const bool png = is_png(bytes), jpeg = is_jpeg(bytes);
  if (!png && !jpeg) throw FileError(where, "not a PNG or JPEG file");

  // The header first: nothing is allocated for a picture we would refuse.
  if (std::uint32_t pw = 0, ph = 0; png && png_header_size(bytes, pw, ph) &&
                                    (pw > static_cast<std::uint32_t>(kMaxImageSide) ||
                                     ph > static_cast<std::uint32_t>(kMaxImageSide)))
    throw FileError(where, size_problem(pw, ph));
  if (whole_file && png)
    if (const std::string problem = png_chunk_problem(bytes); !problem.empty()) throw FileError(where, problem);
  HeaderChecked h;
  h.png = png;
  if (png) {
    const png::Header header = png::read_header(bytes, where);
    h.width = header.width;
    h.height = header.height;
    h.channels = header.channels;
  } else {
    const jpeg::Header header = jpeg::read_header(bytes, where);
    h.width = header.width;
    h.height = header.height;
    h.channels = header.components == 1 ? 1 : 3;  // what decode_image returns for channels 0
  }
  if (h.width <= 0 || h.height <= 0 || h.width > kMaxImageSide || h.height > kMaxImageSide)
    throw FileError(where, size_problem(static_cast<std::uint64_t>(h.width), static_cast<std::uint64_t>(h.height)));
  if (!whole_file) return h;
  if (jpeg && !jpeg_is_complete(bytes)) throw FileError(where, "truncated JPEG (no end-of-image marker)");
  return h;
}

}  // namespace

Image decode_image(const std::string& bytes, const std::string& where, int channels) {
  return decode_image(bytes, where, channels, DecodeProgress{});
}

Image decode_image(const std::string& bytes, const std::string& where, int channels, const DecodeProgress& progress) {
  MIEN_ASSERT(channels >= 0 && channels <= 4, "decode_image: channels 0 (the file's) to 4");
  const HeaderChecked header = check_before_decoding(bytes, where, true);
  Image image;
  if (header.png) {
    image = png::decode(bytes, where, channels, &progress);
  } else {
    jpeg::DecodeOptions options;
    options.channels = channels;
    options.progress = &progress;
    image = jpeg::decode(bytes, where, options);
  }
  if (progress) progress(1.0);
  return image;
}

ImageInfo read_image_info(const std::string& bytes, const std::string& where) {
  const HeaderChecked h = check_before_decoding(bytes, where, false);
  ImageInfo info;
  info.format = h.png ? ImageFormat::png : ImageFormat::jpeg;
  info.width = h.width;
  info.height = h.height;
  info.channels = h.channels;
  return info;
}

void save_png(const std::filesystem::path& path, const Image& image) {
  const std::string where = path.string();
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != image.stride() * static_cast<std::size_t>(image.height))
    throw FileError(where, "cannot save an empty or inconsistent image (" + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + " x " + std::to_string(image.channels) + ")");
  std::string encoded;
  if (!stbi_write_png_to_func(append_bytes, &encoded, image.width, image.height, image.channels,
                              image.pixels.data(), static_cast<int>(image.stride())))
    throw FileError(where, "PNG encoding failed");
  write_file_atomically(path, add_output_mark(std::move(encoded)));
}

Image convert_channels(const Image& image, int channels) {
  MIEN_ASSERT(channels >= 1 && channels <= 4 && image.channels >= 1 && image.channels <= 4,
              "convert_channels: 1 to 4 channels");
  if (channels == image.channels) return image;
  Image out(image.width, image.height, channels);
  const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const int in_c = image.channels;
  const bool in_colour = in_c >= 3, in_alpha = in_c == 2 || in_c == 4;
  const bool out_colour = channels >= 3, out_alpha = channels == 2 || channels == 4;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* s = image.pixels.data() + i * static_cast<std::size_t>(in_c);
    std::uint8_t* d = out.pixels.data() + i * static_cast<std::size_t>(channels);
    std::uint8_t r = s[0], g = in_colour ? s[1] : s[0], b = in_colour ? s[2] : s[0];
    const std::uint8_t a = in_alpha ? s[in_c - 1] : 255;
    if (out_colour) {
      d[0] = r, d[1] = g, d[2] = b;
    } else {
      // BT.601 luma exactly as stb_image computes it (truncating), so that
      // load_image(path, 1) and convert_channels(load_image(path), 1) agree.
      d[0] = static_cast<std::uint8_t>((77u * r + 150u * g + 29u * b) >> 8);
    }
    if (out_alpha) d[channels - 1] = a;
  }
  return out;
}

}  // namespace mien
