#include "gui/app_options.h"

#include <charconv>

#include "mien/error.h"

namespace mien::gui {
namespace {

int parse_positive(const std::string& text, const std::string& flag) {
  int value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value <= 0)
    throw UsageError(flag + ": expected a positive integer, got '" + text + "'");
  return value;
}

}  // namespace

std::string app_usage() { return "usage: mien [FILE...] [flags]\n" + app_flags_help(); }

std::string app_flags_help() {
  return "  FILE                 a photo (.png/.jpg), an annotation (.json/.pts/.tem),\n"
         "                       a training set (.json) or a model (.json)\n"
         "  --window-size WxH    initial window size (default 1280x800)\n"
         "  --view NAME          start in annotate, train, mix or teach\n"
         "  --no-autosave-prompt do not offer to restore <name>.autosave.json\n"
         "  --no-autosave        never write <name>.autosave.json\n"
         "  --print-layout FILE  keep FILE updated with the image views and widget rects (JSON)\n"
         "  --stats              print frame and warp times once a second\n"
         "  --frame-log FILE     write every frame's interval (and the background job's progress) to FILE\n"
         "  --exec \"CMD;CMD ARG\" run app commands (see Help > Commands) after start-up\n"
         "  --empty              do not open the bundled face when no file is given\n";
}

AppOptions parse_app_options(const std::vector<std::string>& args) {
  AppOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(std::string(flag) + ": missing value\n" + app_usage());
      return args[++i];
    };
    if (a == "--window-size") {
      const std::string& v = value("--window-size");
      auto x = v.find('x');
      if (x == std::string::npos) throw UsageError("--window-size: expected WxH, got '" + v + "'");
      o.window_width = parse_positive(v.substr(0, x), "--window-size");
      o.window_height = parse_positive(v.substr(x + 1), "--window-size");
    } else if (a == "--no-autosave-prompt") {
      o.autosave_prompt = false;
    } else if (a == "--no-autosave") {
      o.autosave = false;
    } else if (a == "--print-layout") {
      o.layout_file = value("--print-layout");
    } else if (a == "--stats") {
      o.stats = true;
    } else if (a == "--frame-log") {
      o.frame_log = value("--frame-log");
    } else if (a == "--exec") {
      o.exec = value("--exec");
    } else if (a == "--view") {
      o.start_view = value("--view");
    } else if (a == "--empty") {
      o.no_default_face = true;
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown flag '" + a + "'\n" + app_usage());
    } else {
      o.files.push_back(a);
    }
  }
  return o;
}

}  // namespace mien::gui
