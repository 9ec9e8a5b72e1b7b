#include "mien/paths.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "mien/error.h"

namespace fs = std::filesystem;

namespace mien {
namespace {

// An asset directory is only accepted when it holds the schema: a stale or empty
// directory would otherwise fail later with a less helpful message.
bool is_asset_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::is_regular_file(dir / "fcp30.json", ec);
}

fs::path executable_relative_assets() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path() / ".." / "share" / "mien" / "assets";
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

fs::path asset_dir() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("MIEN_ASSETS"); env && *env) {
    if (is_asset_dir(env)) return fs::path(env);
    tried.push_back(std::string("MIEN_ASSETS=") + env);
  }
#ifdef MIEN_DEFAULT_ASSET_DIR
  if (is_asset_dir(MIEN_DEFAULT_ASSET_DIR)) return fs::path(MIEN_DEFAULT_ASSET_DIR);
  tried.push_back(MIEN_DEFAULT_ASSET_DIR);
#endif
  if (fs::path rel = executable_relative_assets(); !rel.empty()) {
    if (is_asset_dir(rel)) return rel.lexically_normal();
    tried.push_back(rel.lexically_normal().string());
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw FileError("assets", "no asset directory with fcp30.json found (tried " + list + ")");
}

fs::path asset_path(const std::string& relative) { return asset_dir() / relative; }

fs::path data_dir() {
  std::error_code ec;
  if (const char* env = std::getenv("MIEN_DATA"); env && *env) return fs::path(env);
#ifdef MIEN_DEFAULT_DATA_DIR
  if (fs::is_directory(MIEN_DEFAULT_DATA_DIR, ec)) return fs::path(MIEN_DEFAULT_DATA_DIR);
#endif
  if (fs::path exe = fs::read_symlink("/proc/self/exe", ec); !ec) {
    const fs::path rel = (exe.parent_path() / ".." / "share" / "mien" / "data").lexically_normal();
    if (fs::is_directory(rel, ec)) return rel;
  }
#ifdef MIEN_DEFAULT_DATA_DIR
  return fs::path(MIEN_DEFAULT_DATA_DIR);
#else
  return fs::path("data");
#endif
}

const char* version_string() {
#ifdef MIEN_VERSION_STRING
  return MIEN_VERSION_STRING;
#else
  return "unknown";
#endif
}

void write_file_atomically(const fs::path& target, const std::string& contents) {
  // The temporary sits beside the target so the rename stays on one file system
  // (and is therefore atomic). pid + counter keep concurrent writers apart.
  static std::atomic<unsigned> counter{0};
  fs::path dir = target.parent_path();
  fs::path temp = (dir.empty() ? fs::path(".") : dir) /
                  ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter++));
  const std::string t = temp.string();
  int fd = ::open(t.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(target.string(), "cannot create temporary file: " + errno_text());
  auto fail = [&](const std::string& what) {
    std::string reason = what + ": " + errno_text();
    if (fd >= 0) ::close(fd);
    ::unlink(t.c_str());
    throw FileError(target.string(), reason);
  };
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("cannot flush to disk");
  int closed = ::close(fd);
  fd = -1;
  if (closed != 0) fail("cannot close");
  if (::rename(t.c_str(), target.c_str()) != 0) fail("cannot rename temporary file over it");
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw FileError(path.string(), "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string(), std::string("cannot open: ") + errno_text());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(path.string(), "read error");
  return buffer.str();
}

}  // namespace mien
