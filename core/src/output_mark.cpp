#include "mien/output_mark.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace mien {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kIhdrEnd = 8 + 4 + 4 + 13 + 4;  // signature, then IHDR's length, type, data, CRC
constexpr std::size_t kScanBytes = 4096;


void append_chunk_field_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

std::uint32_t chunk_field_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

bool starts_as_png(const std::string& bytes) {
  return bytes.size() >= kIhdrEnd && std::memcmp(bytes.data(), kPngSignature.data(), kPngSignature.size()) == 0 &&
         bytes.compare(12, 4, "IHDR") == 0 && chunk_field_u32(bytes, 8) == 13;
}

std::string mark_chunk_data() {
  std::string data = kOutputMarkKeyword;
  data.push_back('\0');
  data += kOutputMarkText;
  return data;
}

}  // namespace

// Written here because the few bytes of one chunk do not justify linking zlib into core.
std::uint32_t png_chunk_crc(const std::string& type_and_data) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char b : type_and_data) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

std::string add_output_mark(std::string png) {
  if (!starts_as_png(png)) return png;
  const std::string typed = "tEXt" + mark_chunk_data();
  std::string chunk;
  append_chunk_field_u32(chunk, static_cast<std::uint32_t>(typed.size() - 4));
  chunk += typed;
  append_chunk_field_u32(chunk, png_chunk_crc(typed));
  png.insert(kIhdrEnd, chunk);
  return png;
}

bool is_mien_output(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::string head(kScanBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (!starts_as_png(head)) return false;
  // Walk the chunks up to the image data (metadata chunks come before IDAT).
  const std::string wanted = mark_chunk_data();
  for (std::size_t at = 8; at + 8 <= head.size();) {
    const std::uint32_t length = chunk_field_u32(head, at);
    const std::string type = head.substr(at + 4, 4);
    if (type == "IDAT" || type == "IEND") return false;
    if (type == "tEXt" && length == wanted.size() && at + 8 + length <= head.size() &&
        head.compare(at + 8, length, wanted) == 0)
      return true;
    if (length > kScanBytes) return false;
    at += 12 + static_cast<std::size_t>(length);
  }
  return false;
}

}  // namespace mien
