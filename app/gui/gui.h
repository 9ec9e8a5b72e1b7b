#pragma once
// The desktop app (GLFW + Dear ImGui). `args` are the command-line arguments after the
// program name that are not a CLI command: files to open and app flags.

#include <string>
#include <vector>

namespace mien::gui {

/// Runs the app until its window closes; returns the process exit code.
int run_app(const std::vector<std::string>& args);

}  // namespace mien::gui
