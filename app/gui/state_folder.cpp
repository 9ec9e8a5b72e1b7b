#include "gui/state_folder.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fs = std::filesystem;

namespace mien::gui {
namespace {

/// FNV-1a: a name for a folder that is stable across runs and builds.
std::string folder_key(const fs::path& dir) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : dir.string()) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

fs::path absolute_folder(const fs::path& file) {
  std::error_code ec;
  fs::path abs = fs::absolute(file, ec);
  return (ec ? file : abs).lexically_normal().parent_path();
}

}  // namespace

fs::path state_folder() {
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return fs::path(xdg) / "mien";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".local" / "state" / "mien";
  return {};
}

bool folder_writable(const fs::path& dir) {
  return ::access((dir.empty() ? fs::path(".") : dir).c_str(), W_OK | X_OK) == 0;
}

bool kept_in_state_folder(const fs::path& file) {
  return !file.empty() && !folder_writable(absolute_folder(file)) && !state_folder().empty();
}

fs::path writable_place_for(const fs::path& file) {
  if (!kept_in_state_folder(file)) return file;
  const fs::path folder = absolute_folder(file);
  const fs::path dir = state_folder() / folder_key(folder);
  std::error_code ec;
  fs::create_directories(dir, ec);
  // A note for a person looking into the state folder: which folder this one stands in for.
  if (!fs::exists(dir / "FOLDER.txt", ec))
    if (std::FILE* f = std::fopen((dir / "FOLDER.txt").c_str(), "w")) {
      std::fprintf(f, "%s\n", folder.c_str());
      std::fclose(f);
    }
  return dir / file.filename();
}

}  // namespace mien::gui
