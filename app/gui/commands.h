#pragma once
// Every user action is a named command. Menus, key bindings, the --exec scripts and
// the undo labels all go through this one registry, so what a menu does and what a
// script does cannot drift apart.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mien::gui {

struct Command {
  std::string name;       ///< stable id, e.g. "file.save", "mix.preset.happy"
  std::string label;      ///< menu text
  std::string shortcut;   ///< shown in menus, e.g. "Ctrl+S" (bindings are separate)
  std::function<void(const std::string& arg)> run;
  std::function<bool()> enabled;  ///< empty = always enabled
};

/// A key chord bound to a command. `key` is a GLFW key code.
struct KeyBinding {
  int key = 0;
  bool ctrl = false;
  bool shift = false;
  std::string command;
};

class CommandRegistry {
 public:
  void add(Command c);
  const Command* find(const std::string& name) const;
  bool is_enabled(const std::string& name) const;
  /// Runs a command by name; false (and nothing run) when unknown or disabled.
  bool run(const std::string& name, const std::string& arg = {});
  /// Runs "name arg; name; ..." (whitespace separates a command from its argument).
  /// Returns the names that were unknown or disabled.
  std::vector<std::string> run_script(const std::string& script);
  const std::map<std::string, Command>& all() const { return commands_; }

  void bind(KeyBinding b) { bindings_.push_back(std::move(b)); }
  const std::vector<KeyBinding>& bindings() const { return bindings_; }

 private:
  std::map<std::string, Command> commands_;
  std::vector<KeyBinding> bindings_;
};

/// Splits a --exec script into (name, argument) steps.
std::vector<std::pair<std::string, std::string>> split_script(const std::string& script);

}  // namespace mien::gui
