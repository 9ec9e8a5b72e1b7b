#pragma once
// The recently opened files, newest first, kept in $XDG_CONFIG_HOME/mien/recent.json
// (default ~/.config/mien/recent.json), written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace mien::gui {

class RecentFiles {
 public:
  /// Loads the list; a missing or unreadable file gives an empty list (never throws).
  explicit RecentFiles(std::filesystem::path file = default_file());
  /// Moves `path` (made absolute) to the front and saves. Returns an error message or "".
  std::string add(const std::filesystem::path& path);
  const std::vector<std::string>& entries() const { return entries_; }
  std::string clear();
  static std::filesystem::path default_file();

 private:
  std::string save() const;
  std::filesystem::path file_;
  std::vector<std::string> entries_;
};

}  // namespace mien::gui
