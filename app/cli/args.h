#pragma once
// A small, strict option parser shared by the CLI commands.
//   ArgParser p("synth", "Synthesize an expression on a face.");
//   p.option("face", "IMG", "face photo (default: the bundled face)");
//   p.flag("verbose", "print more");
//   if (!p.parse(args)) return 0;   // --help was printed
//   auto face = p.value("face");
// Unknown options, missing values and stray positionals throw UsageError (exit 2).

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mien/error.h"
#include "mien/types.h"

namespace mien::cli {

using mien::UsageError;  // core/include/mien/error.h: bad usage, exit 2

class ArgParser {
 public:
  ArgParser(std::string command, std::string summary);

  /// `--name VALUE` (also `--name=VALUE`); `short_name` like "o" gives `-o VALUE`.
  ArgParser& option(const std::string& name, const std::string& value_name,
                    const std::string& help, const std::string& short_name = {});
  ArgParser& flag(const std::string& name, const std::string& help);
  /// Positional arguments: `name` is shown in the usage line; `min`..`max` accepted.
  ArgParser& positionals(const std::string& name, std::size_t min, std::size_t max,
                         const std::string& help);
  /// Free text appended to --help (examples, notes).
  ArgParser& epilog(const std::string& text);

  /// Parses; returns false when --help was asked for (usage printed to stdout).
  bool parse(const std::vector<std::string>& args);

  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  /// Value that must be given (UsageError naming the option otherwise).
  std::string required(const std::string& name) const;
  bool has(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  std::string usage() const;
  /// The command's name ("synth"), for messages.
  const std::string& command() const { return command_; }

  /// Parses an integer/double option value strictly (UsageError naming the option).
  int int_value(const std::string& name, int fallback) const;
  double double_value(const std::string& name, double fallback) const;

 private:
  struct Spec {
    std::string name, short_name, value_name, help;
    bool takes_value = false;
  };
  const Spec* find(const std::string& word) const;

  std::string command_, summary_, epilog_;
  std::vector<Spec> specs_;
  std::string positional_name_, positional_help_;
  std::size_t positional_min_ = 0, positional_max_ = 0;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};


}  // namespace mien::cli
