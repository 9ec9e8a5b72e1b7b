#include "gui/recent_files.h"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/paths.h"

namespace mien::gui {
namespace {
constexpr std::size_t kMaxRecent = 12;
}

std::filesystem::path RecentFiles::default_file() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "mien" / "recent.json";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".config" / "mien" / "recent.json";
  return {};
}

RecentFiles::RecentFiles(std::filesystem::path file) : file_(std::move(file)) {
  if (file_.empty()) return;
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file_, ec)) return;
    auto j = read_json_file(file_, kSmallJsonLimits);
    for (const auto& e : j.at("recent"))
      if (e.is_string()) entries_.push_back(e.get<std::string>());
  } catch (const std::exception&) {
    entries_.clear();  // a broken list is not worth a message: it is rewritten on next open
  }
}

std::string RecentFiles::add(const std::filesystem::path& path) {
  std::error_code ec;
  std::string abs = std::filesystem::absolute(path, ec).lexically_normal().string();
  if (ec) abs = path.string();
  entries_.erase(std::remove(entries_.begin(), entries_.end(), abs), entries_.end());
  entries_.insert(entries_.begin(), abs);
  if (entries_.size() > kMaxRecent) entries_.resize(kMaxRecent);
  return save();
}

std::string RecentFiles::clear() {
  entries_.clear();
  return save();
}

std::string RecentFiles::save() const {
  if (file_.empty()) return {};
  try {
    std::filesystem::create_directories(file_.parent_path());
    nlohmann::json j = {{"format", "mien-recent"}, {"version", 1}, {"recent", entries_}};
    write_file_atomically(file_, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    return std::string("could not save the recent-files list: ") + e.what();
  }
  return {};
}

}  // namespace mien::gui
