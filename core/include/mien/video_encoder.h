#pragma once
// GIF and MP4 from a numbered PNG sequence, through Debian's ffmpeg, run by argv
// (posix_spawn: no shell, so no quoting of paths). Shared by `mien animate` and the
// app's animation export. Where ffmpeg is absent the callers say so and offer PNG frames.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mien {

/// The ffmpeg to run: $MIEN_FFMPEG when set (a path, or a name searched on PATH), else
/// "ffmpeg" on PATH; nullopt when it cannot be found or is not executable.
std::optional<std::filesystem::path> find_ffmpeg();

/// The message for a missing ffmpeg, naming what to install.
std::string ffmpeg_missing_message();

struct ProcessResult {
  int exit_code = -1;   ///< the program's exit status; 128 + signal when killed by one
  std::string output;   ///< its stdout and stderr, interleaved
};

/// Runs `argv[0]` (a path) with `argv`, stdin from /dev/null, waits for it. Error when
/// it cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv);

/// Encodes `frame_pattern` (e.g. "dir/frame_%03d.png", numbered from 0) at `fps` frames
/// per second into `output`, whose extension (.gif or .mp4) picks the format. GIF: a
/// palette made from the frames themselves (ffmpeg's default palette bands skin); MP4:
/// H.264, yuv420p, even sides (what players accept). Written atomically (a temporary
/// beside the output, renamed over it). Error with ffmpeg's own message when it fails
/// or is absent.
void encode_video(const std::string& frame_pattern, double fps, const std::filesystem::path& output);

}  // namespace mien
