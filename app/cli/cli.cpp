// `mien <command>`: the command table, --help / --version, and the one place where
// errors become exit codes (0 ok, 1 bad input, 2 bad usage).
#include "cli/cli.h"

#include <cstdio>
#include <exception>
#include <string>

#include "cli/args.h"
#include "gui/app_options.h"
#include "mien/error.h"
#include "mien/paths.h"

namespace mien::cli {
namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args&);
};

constexpr Command kCommands[] = {
    {"synth", "synthesize an expression on a face and write a PNG", cmd_synth},
    {"warp", "warp an image so that one point set moves onto another", cmd_warp},
    {"train", "train an expression model (rbn1, rbn2, ...) from a training set", cmd_train},
    {"convert", "convert landmark files between .json, .pts and .tem", cmd_convert},
    {"detect", "place the 30 FCPs automatically (dlib) and write an annotation", cmd_detect},
    {"overlay", "draw a face's FCPs, their names and its face frame into a PNG", cmd_overlay},
    {"eval", "measure smile transfer on real faces (London layout)", cmd_eval},
    {"sheet", "render a contact sheet like the paper's Figure 2", cmd_sheet},
    {"batch", "synthesize many faces x many expressions (manifest or folder), on all cores", cmd_batch},
    {"animate", "an expression sequence (continuum) as PNG frames, a GIF or an MP4", cmd_animate},
    {"teach", "render one step of the Teach view (the method, step by step) into a PNG", cmd_teach},
};

void print_help() {
  std::printf(
      "mien %s: facial expression synthesis by RBF networks and image warping\n\n"
      "usage: mien                      open the desktop app on the bundled face\n"
      "       mien FILE...              open photos, annotations or training sets in the app\n"
      "       mien <command> [options]  run a headless command (no display needed)\n\n"
      "commands:\n",
      version_string());
  for (const auto& c : kCommands) std::printf("  %-9s %s\n", c.name, c.summary);
  std::printf(
      "\nEvery command takes --help. Exit codes: 0 success, 1 bad input, 2 bad usage.\n"
      "Bundled files live in the asset directory (override with MIEN_ASSETS).\n"
      "\nThe desktop app, mien [FILE...] [flags]:\n%s",
      gui::app_flags_help().c_str());
}

}  // namespace

bool is_command(std::string_view word) {
  if (word == "--help" || word == "-h" || word == "help" || word == "--version") return true;
  for (const auto& c : kCommands)
    if (word == c.name) return true;
  return false;
}

int exit_code_for(std::string_view who, const std::exception& e) {
  const std::string name(who);
  if (dynamic_cast<const UsageError*>(&e)) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 2;
  }
  // mien::Error (a file, the data, GL that failed) and anything else: bad input.
  std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
  return 1;
}

int run_guarded(std::string_view who, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return exit_code_for(who, e);
  }
}

int run(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "--help";
  if (name == "--help" || name == "-h" || name == "help") {
    print_help();
    return 0;
  }
  if (name == "--version") {
    std::printf("mien %s\n", version_string());
    return 0;
  }
  const Args args(argv + 2, argv + argc);
  for (const auto& c : kCommands)
    if (name == c.name) return run_guarded(std::string("mien ") + c.name, [&] { return c.run(args); });
  return run_guarded("mien", [&]() -> int { throw UsageError("unknown command '" + name + "' (see mien --help)"); });
}

}  // namespace mien::cli
