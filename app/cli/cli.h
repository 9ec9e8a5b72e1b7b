#pragma once
// The headless command-line front end: `mien <command> [options]`.
// Exit codes: 0 success, 1 bad input (message names the file and the problem),
// 2 bad usage. No command needs a display.

#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mien::cli {

using Args = std::vector<std::string>;  ///< arguments after the command name

/// True when `word` names a command (or is --help / --version).
bool is_command(std::string_view word);

/// Runs `mien <argv[1]> ...` (an unknown name is bad usage); returns the exit code.
int run(int argc, char** argv);

/// The one place where errors become exit codes, for the commands and the app alike:
/// prints "<who>: <message>" for a mien::UsageError and returns 2 (bad usage), prints
/// "<who>: error: <message>" for anything else and returns 1 (bad input: a file, the
/// data, GL that failed).
int exit_code_for(std::string_view who, const std::exception& e);

/// Runs `body` and returns its exit code, or exit_code_for what it throws.
int run_guarded(std::string_view who, const std::function<int()>& body);

// One function per command, each in its own cmd_<name>.cpp.
int cmd_synth(const Args& args);
int cmd_warp(const Args& args);
int cmd_train(const Args& args);
int cmd_convert(const Args& args);
int cmd_eval(const Args& args);
int cmd_sheet(const Args& args);   ///< contact sheet like the paper's Figure 2
int cmd_detect(const Args& args);
int cmd_overlay(const Args& args);
int cmd_batch(const Args& args);    ///< many faces x many expressions, on all cores
int cmd_animate(const Args& args);  ///< an expression sequence as PNG frames, GIF or MP4
int cmd_teach(const Args& args);   ///< one Teach step as a PNG (cmd_teach.cpp: renders the app's Teach page, gui/teach_offscreen.h)

}  // namespace mien::cli
