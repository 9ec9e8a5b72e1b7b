#pragma once
// The headless command-line front end: `mien <command> [options]`.
// Exit codes: 0 success, 1 bad input (message names the file and the problem),
// 2 bad usage. No command needs a display.

#include <string>
#include <string_view>
#include <vector>

namespace mien::cli {

using Args = std::vector<std::string>;  ///< arguments after the command name

/// True when `word` names a command (or is --help / --version).
bool is_command(std::string_view word);

/// Runs `mien <argv[1]> ...`; returns the exit code.
int run(int argc, char** argv);

// One function per command, each in its own cmd_<name>.cpp.
int cmd_synth(const Args& args);
int cmd_warp(const Args& args);
int cmd_train(const Args& args);
int cmd_convert(const Args& args);
int cmd_eval(const Args& args);
int cmd_sheet(const Args& args);   ///< contact sheet like the paper's Figure 2
int cmd_detect(const Args& args);
int cmd_overlay(const Args& args);

}  // namespace mien::cli
