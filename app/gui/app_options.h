#pragma once
// Command-line flags of the desktop app (everything after `mien` that is not a CLI
// command). Files are opened in order; flags make the app drivable by scripts and tests.

#include <optional>
#include <string>
#include <vector>

namespace mien::gui {

struct AppOptions {
  std::vector<std::string> files;    ///< photos, annotations, training sets, models to open
  int window_width = 1280;           ///< --window-size WxH (screen pixels)
  int window_height = 800;
  bool autosave_prompt = true;       ///< --no-autosave-prompt: do not offer a found autosave
  bool autosave = true;              ///< --no-autosave: never write <name>.autosave.json
  std::string layout_file;           ///< --print-layout FILE: image-view rects and widget rects as JSON
  bool stats = false;                ///< --stats: print frame times once a second
  std::string frame_log;             ///< --frame-log FILE: every frame's interval (frame_log.h)
  std::string exec;                  ///< --exec "cmd;cmd arg;...": commands run after the first frames
  std::string start_view;            ///< --view annotate|train|mix|teach
  bool no_default_face = false;      ///< --empty: start without the bundled face
  bool help = false;
};

/// Parses the app's arguments. Throws mien::UsageError with a usage hint on a bad flag.
AppOptions parse_app_options(const std::vector<std::string>& args);

/// The flags, one per line, for --help.
std::string app_usage();
/// The FILE and flag lines of app_usage, for `mien --help`.
std::string app_flags_help();

}  // namespace mien::gui
