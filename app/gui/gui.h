#pragma once
// The desktop app (GLFW + Dear ImGui). `args` are the command-line arguments after the
// program name that are not a CLI command: files to open and app flags.

#include <string>
#include <vector>

namespace mien::gui {

/// Runs the app until its window closes and returns 0; --help prints the flags. Throws
/// mien::UsageError for a bad flag, mien::Error when no window can be had or the app
/// fails (main maps them to exit codes through cli::run_guarded).
int run_app(const std::vector<std::string>& args);

}  // namespace mien::gui
