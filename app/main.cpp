// mien: `mien <command> ...` runs a headless command (see `mien --help`);
// anything else (no arguments, or files to open) starts the desktop app.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli.h"
#include "gui/gui.h"

namespace {

// A word that is neither a command nor a file, and does not even look like a path
// ("mien trian"), is a mistyped command: say so rather than open a window on it.
bool looks_like_mistyped_command(const std::string& word) {
  if (word.empty() || word[0] == '-') return false;
  if (std::filesystem::exists(word)) return false;
  return word.find('.') == std::string::npos && word.find('/') == std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (mien::cli::is_command(argv[1]) || looks_like_mistyped_command(argv[1])))
    return mien::cli::run(argc, argv);  // a mistyped command is reported there (exit 2)
  const std::vector<std::string> args(argv + 1, argv + argc);
  return mien::cli::run_guarded("mien", [&] { return mien::gui::run_app(args); });
}
