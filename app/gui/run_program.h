#pragma once
// Running an external program (ffmpeg) with an argument vector: no shell, so no
// quoting to get wrong and nothing in a file name is ever interpreted.

#include <string>
#include <vector>

namespace mien::gui {

/// True when an executable named `name` is in one of $PATH's directories.
bool program_on_path(const std::string& name);

/// Runs argv[0] (looked up on $PATH) with the arguments argv[1..], waits for it and
/// returns its exit status; -1 when it could not be started or did not exit normally.
/// Its standard output and error are the app's.
int run_program(const std::vector<std::string>& argv);

}  // namespace mien::gui
