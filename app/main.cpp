// mien: `mien <command> ...` runs a headless command (see `mien --help`);
// anything else (no arguments, or files to open) starts the desktop app.
#include <cstdio>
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
  if (argc > 1 && mien::cli::is_command(argv[1])) return mien::cli::run(argc, argv);
  if (argc > 1 && looks_like_mistyped_command(argv[1])) {
    std::fprintf(stderr, "mien: unknown command '%s' (see mien --help)\n", argv[1]);
    return 2;
  }
  return mien::gui::run_app(std::vector<std::string>(argv + 1, argv + argc));
}
