#pragma once
// Marks the PNGs mien writes as mien's, so that a folder scan for faces to annotate
// (the app's "Open folder as queue", `mien batch --faces`) can leave them out. A user
// who exports frames, animations or contact sheets next to the photos (the dialogs
// offer the photo's folder) would otherwise find them in the queue as new faces: a
// new-user walk-through opened a folder of 10 photos as a queue of 36.
//
// The mark is a PNG tEXt chunk "Software" = "mien" right after IHDR (PNG 1.2, section
// 4.2.3: a registered keyword, ignored by every viewer), so any tool can read it.

#include <cstdint>
#include <filesystem>
#include <string>

namespace mien {

/// The tEXt chunk's keyword and text.
inline constexpr const char* kOutputMarkKeyword = "Software";
inline constexpr const char* kOutputMarkText = "mien";

/// PNG's CRC-32 (ISO 3309, zlib's crc32) over a chunk's type and data.
std::uint32_t png_chunk_crc(const std::string& type_and_data);

/// `png` (a whole encoded PNG, IHDR first as the format requires) with the mark
/// inserted after IHDR. Bytes that do not start with a PNG signature and an IHDR chunk
/// come back unchanged.
std::string add_output_mark(std::string png);

/// True when the file is a PNG whose chunks before the image data carry the mark.
/// Reads at most the file's first 4 KB; false for anything unreadable or not a PNG.
bool is_mien_output(const std::filesystem::path& file);

}  // namespace mien
