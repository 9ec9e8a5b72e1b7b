// mien: `mien <command> ...` runs a headless command (see `mien --help`);
// anything else (no arguments, or files to open) starts the desktop app.
#include <string>
#include <vector>

#include "cli/cli.h"
#include "gui/gui.h"

int main(int argc, char** argv) {
  if (argc > 1 && mien::cli::is_command(argv[1])) return mien::cli::run(argc, argv);
  return mien::gui::run_app(std::vector<std::string>(argv + 1, argv + argc));
}
