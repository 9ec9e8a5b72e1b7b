#include "mien/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mien/error.h"

extern char** environ;

namespace fs = std::filesystem;

namespace mien {
namespace {

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::optional<fs::path> on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return executable(name) ? std::optional<fs::path>(name) : std::nullopt;
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  const std::string p = path;
  for (std::size_t start = 0; start <= p.size();) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    const fs::path candidate = fs::path(end > start ? p.substr(start, end - start) : ".") / name;
    if (executable(candidate)) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<fs::path> find_ffmpeg() {
  const char* env = std::getenv("MIEN_FFMPEG");
  return on_path(env && *env ? env : "ffmpeg");
}

std::string ffmpeg_missing_message() {
  return "ffmpeg is not installed (Debian: apt-get install ffmpeg; scripts/setup.sh installs it), so no GIF or "
         "MP4 can be made; write PNG frames instead (-o FOLDER)";
}

ProcessResult run_process(const std::vector<std::string>& argv) {
  if (argv.empty()) throw Error("run_process: no program");
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw Error(std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (rc != 0) {
    ::close(pipe_fds[0]);
    throw Error("cannot run " + argv[0] + ": " + std::strerror(rc));
  }
  ProcessResult result;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return result;
}

void encode_video(const std::string& frame_pattern, double fps, const fs::path& output) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) throw Error(output.string() + ": " + ffmpeg_missing_message());
  const std::string ext = output.extension().string();
  if (ext != ".gif" && ext != ".mp4") throw UsageError(output.string() + ": expected a .gif or .mp4 file");
  // ffmpeg picks the container from the name, so the temporary keeps the extension.
  fs::path temporary = output;
  std::string hidden = output.stem().string();  // built in place: GCC 12 warns falsely on "." + string (-Wrestrict)
  hidden.insert(0, 1, '.');
  temporary.replace_filename(hidden + ".tmp-" + std::to_string(::getpid()) + ext);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps);
  std::vector<std::string> argv = {ffmpeg->string(), "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                   "-start_number", "0", "-i", frame_pattern};
  if (ext == ".gif") {
    argv.insert(argv.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-loop", "0"});
  } else {
    // H.264's yuv420p wants even sides: an odd side loses its last row or column (a crop
    // keeps every other pixel as rendered, where scaling to the even size would blur all).
    argv.insert(argv.end(), {"-vf", "crop=trunc(iw/2)*2:trunc(ih/2)*2:0:0", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                             "-movflags", "+faststart"});
  }
  argv.push_back(temporary.string());
  const ProcessResult r = run_process(argv);
  std::error_code ec;
  if (r.exit_code != 0 || !fs::is_regular_file(temporary, ec) || fs::file_size(temporary, ec) == 0) {
    fs::remove(temporary, ec);
    std::string message = r.output;
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    throw FileError(output.string(), "ffmpeg failed (exit " + std::to_string(r.exit_code) + ")" +
                                         (message.empty() ? std::string() : ": " + message));
  }
  fs::rename(temporary, output, ec);
  if (ec) {
    fs::remove(temporary);
    throw FileError(output.string(), "cannot rename the finished video into place: " + ec.message());
  }
}

}  // namespace mien
