#include "mien/paths.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cassert>
#include <cctype>
#include <limits>
#include <mutex>
#include <set>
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

namespace {

thread_local OutputTransaction* current_transaction = nullptr;

/// Follows a chain of symlinks to the file they finally name (which need not exist),
/// so that a replaced output keeps the link. Stops after 40 hops (a loop).
fs::path resolve_symlinks(const fs::path& target) {
  fs::path p = target;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) return p;
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  throw FileError(target.string(), "too many levels of symbolic links");
}

/// ".NAME.tmp-PID-N" -> PID, or 0 when `name` is not one of our temporaries.
pid_t temp_owner(const std::string& name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  const auto tag = name.rfind(".tmp-");
  if (tag == std::string::npos || tag == 0) return 0;
  std::size_t i = tag + 5, j = i;
  while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
  if (j == i || j >= name.size() || name[j] != '-') return 0;
  std::size_t k = j + 1;
  if (k >= name.size()) return 0;
  for (std::size_t m = k; m < name.size(); ++m)
    if (!std::isdigit(static_cast<unsigned char>(name[m]))) return 0;
  long pid = 0;
  try {
    pid = std::stol(name.substr(i, j - i));
  } catch (const std::exception&) {
    return 0;
  }
  return pid > 0 && pid <= std::numeric_limits<pid_t>::max() ? static_cast<pid_t>(pid) : 0;
}

/// Removes the temporaries of writers that no longer run (killed mid-write). A PID that
/// is alive (ours, another mien, or an unrelated process that reused the number) keeps
/// its file: only a PID that does not exist proves the writer is gone.
/// Once per folder per process: a run writing 10,000 frames lists the folder once.
void remove_stale_temporaries(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> done;
  {
    std::error_code ec;
    const fs::path key = fs::absolute(dir, ec);
    const std::lock_guard<std::mutex> lock(mutex);
    if (!done.insert((ec ? dir : key).string()).second) return;
  }
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const pid_t pid = temp_owner(name);
    if (pid == 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    if (it->is_regular_file(rm)) fs::remove(it->path(), rm);
  }
}

}  // namespace

void write_file_atomically(const fs::path& requested, const std::string& contents) {
  // Written through a symlink: the link's final target is what gets replaced.
  const fs::path target = resolve_symlinks(requested);
  // The temporary sits beside the target so the rename stays on one file system
  // (and is therefore atomic). pid + counter keep concurrent writers apart.
  static std::atomic<unsigned> counter{0};
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  remove_stale_temporaries(dir);
  fs::path temp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                         std::to_string(counter++));
  const std::string t = temp.string();
  struct stat old {};
  const bool replacing = ::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  int fd = ::open(t.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, replacing ? 0600 : 0666);
  if (fd < 0) throw FileError(requested.string(), "cannot create temporary file: " + errno_text());
  auto fail = [&](const std::string& what) {
    std::string reason = what + ": " + errno_text();
    if (fd >= 0) ::close(fd);
    ::unlink(t.c_str());
    throw FileError(requested.string(), reason);
  };
  if (replacing) {
    // The replacement keeps the old file's owner (where we may) and permission bits: a
    // 0600 annotation stays private. Owner first: chown may clear set-id bits.
    if (::fchown(fd, old.st_uid, old.st_gid) != 0) { /* not ours to give away: keep ours */ }
    if (::fchmod(fd, old.st_mode & 07777) != 0) fail("cannot copy the permissions of the file it replaces");
  }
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
  if (current_transaction) {
    current_transaction->stage({temp, target});
    return;
  }
  if (::rename(t.c_str(), target.c_str()) != 0) fail("cannot rename temporary file over it");
}

OutputTransaction::OutputTransaction() {
  assert(current_transaction == nullptr && "OutputTransaction: not nestable");
  current_transaction = this;
}

OutputTransaction::~OutputTransaction() {
  if (current_transaction == this) current_transaction = nullptr;
  for (const Staged& s : staged_) ::unlink(s.temp.c_str());
}

void OutputTransaction::commit() {
  current_transaction = nullptr;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].temp.c_str(), staged_[i].target.c_str()) != 0) {
      const std::string reason = errno_text();
      const std::string target = staged_[i].target.string();
      for (std::size_t k = i; k < staged_.size(); ++k) ::unlink(staged_[k].temp.c_str());
      staged_.clear();
      throw FileError(target, "cannot rename temporary file over it: " + reason);
    }
  }
  staged_.clear();
}

namespace {

/// The file's device and inode when it exists; else its absolute path with the folder
/// resolved (symlinks, "..") and the name kept.
struct Identity {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
};

Identity identity_of(const fs::path& p) {
  Identity id;
  struct stat st {};
  if (::stat(p.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  const fs::path resolved = ec ? p : fs::weakly_canonical(abs, ec);
  id.path = (ec ? abs : resolved).lexically_normal().string();
  return id;
}

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
  const Identity x = identity_of(a), y = identity_of(b);
  if (x.exists != y.exists) return false;
  return x.exists ? x.dev == y.dev && x.ino == y.ino : x.path == y.path;
}

void refuse_outputs_over_inputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        throw UsageError(out.what + " " + out.path.string() + " is the same file as " + in.what + " " +
                         in.path.string() + ": an output may not replace an input (choose another output path)");
    for (std::size_t k = 0; k < i; ++k)
      if (!outputs[k].path.empty() && same_file(out.path, outputs[k].path))
        throw UsageError(out.what + " " + out.path.string() + " is the same file as " + outputs[k].what + " " +
                         outputs[k].path.string() + ": two outputs cannot share a file");
  }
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
