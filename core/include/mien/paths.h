#pragma once
// Where mien finds its bundled files. Order: the MIEN_ASSETS environment variable,
// then the source tree's assets/ (compiled in), then ../share/mien/assets next to the
// executable. Throws FileError naming every place tried when none exists.

#include <filesystem>
#include <string>

namespace mien {

std::filesystem::path asset_dir();

/// asset_dir() / relative, without checking that the file exists.
std::filesystem::path asset_path(const std::string& relative);

/// The bundled real-face sets (data/london, data/lisa: CC BY 4.0, see their
/// ATTRIBUTION.md). Order: the MIEN_DATA environment variable, then the source tree's
/// data/ (compiled in), then ../share/mien/data next to the executable. Returns the
/// first that exists, else the compiled-in path (callers name it in their message).
std::filesystem::path data_dir();

/// "0.1.0"
const char* version_string();

/// Writes `contents` to `target` atomically: a temporary file beside it, flushed, then
/// renamed over the target. On any failure the temporary is removed, the previous
/// target is left untouched, and FileError(target, reason) is thrown.
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

/// Reads a whole file; FileError when it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

}  // namespace mien
