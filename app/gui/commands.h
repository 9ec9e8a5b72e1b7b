#pragma once
// Every user action is a named command. Menus, key bindings, the --exec scripts and
// the undo labels all go through this one registry; a command's shortcuts are declared
// once, with it, and both the menu text and the key binding are read from there, so
// what a menu says, what a key does and what a script does cannot drift apart.

#include <functional>
#include <map>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only (GLFW_KEY_*): nothing here calls GLFW

namespace mien::gui {

/// GLFW's modifier bits, as KeyEvent::mods carries them.
inline constexpr int kModShift = GLFW_MOD_SHIFT;
inline constexpr int kModControl = GLFW_MOD_CONTROL;

/// A key chord. `key` is a GLFW key code.
struct Shortcut {
  int key = 0;
  bool ctrl = false;
  bool shift = false;
  bool operator==(const Shortcut&) const = default;
};

/// "Ctrl+Shift+Z", "F1", "Backspace".
std::string shortcut_text(const Shortcut& s);

struct Command {
  std::string name;                 ///< stable id, e.g. "file.save", "mix.preset.happy"
  std::string label;                ///< menu text
  std::vector<Shortcut> shortcuts;  ///< the key chords that run it (the first is the main one)
  std::function<void(const std::string& arg)> run;
  std::function<bool()> enabled;    ///< empty = always enabled
  /// The shortcuts as a menu shows them: "Ctrl+Shift+Z / Ctrl+Y", or "".
  std::string shortcut_text() const;
};

class CommandRegistry {
 public:
  /// Adds a command; DataError when its name is taken, or one of its chords is and either
  /// command has no `enabled` condition (a chord is shared only by commands that say when
  /// they apply, e.g. in different views).
  void add(Command c);
  const Command* find(const std::string& name) const;
  bool is_enabled(const std::string& name) const;
  /// Runs a command by name; false (and nothing run) when unknown or disabled.
  bool run(const std::string& name, const std::string& arg = {});
  /// Runs "name arg; name; ..." (whitespace separates a command from its argument).
  /// Returns the names that were unknown or disabled.
  std::vector<std::string> run_script(const std::string& script);
  const std::map<std::string, Command>& all() const { return commands_; }
  /// The command a chord runs, or nullptr.
  const Command* bound_to(const Shortcut& chord) const;
  /// The enabled command among those sharing a chord (PgDn: the Teach step or the queue's
  /// next face, by view), or nullptr.
  const Command* bound_to_enabled(const Shortcut& chord) const;
  /// "Save (Ctrl+S)": a button's text with the command's main shortcut.
  std::string label_with_shortcut(const std::string& text, const std::string& name) const;

 private:
  std::map<std::string, Command> commands_;
};

/// Splits a --exec script into (name, argument) steps.
std::vector<std::pair<std::string, std::string>> split_script(const std::string& script);

}  // namespace mien::gui
