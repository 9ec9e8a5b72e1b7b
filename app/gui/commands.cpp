#include "gui/commands.h"

#include <algorithm>

#include "mien/error.h"

namespace mien::gui {
namespace {

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(" \t\n");
  return s.substr(b, e - b + 1);
}

std::string key_name(int key) {
  if ((key >= GLFW_KEY_A && key <= GLFW_KEY_Z) || (key >= GLFW_KEY_0 && key <= GLFW_KEY_9))
    return std::string(1, static_cast<char>(key));  // GLFW's codes are the ASCII letters and digits
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25) return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
  switch (key) {
    case GLFW_KEY_BACKSPACE: return "Backspace";
    case GLFW_KEY_TAB: return "Tab";
    case GLFW_KEY_ENTER: return "Enter";
    case GLFW_KEY_ESCAPE: return "Esc";
    case GLFW_KEY_DELETE: return "Delete";
    case GLFW_KEY_SPACE: return "Space";
    case GLFW_KEY_PAGE_DOWN: return "PgDn";
    case GLFW_KEY_PAGE_UP: return "PgUp";
    default: return "key " + std::to_string(key);
  }
}

}  // namespace

std::string shortcut_text(const Shortcut& s) {
  return std::string(s.ctrl ? "Ctrl+" : "") + (s.shift ? "Shift+" : "") + key_name(s.key);
}

std::string Command::shortcut_text() const {
  std::string text;
  for (const Shortcut& s : shortcuts) text += (text.empty() ? "" : " / ") + gui::shortcut_text(s);
  return text;
}

void CommandRegistry::add(Command c) {
  if (commands_.count(c.name)) throw DataError("command " + c.name + " is declared twice");
  for (const Shortcut& s : c.shortcuts)
    for (const auto& [name, other] : commands_)
      if (std::find(other.shortcuts.begin(), other.shortcuts.end(), s) != other.shortcuts.end() &&
          (!other.enabled || !c.enabled))
        throw DataError("commands " + other.name + " and " + c.name + " both claim " + gui::shortcut_text(s));
  std::string name = c.name;
  commands_[name] = std::move(c);
}

const Command* CommandRegistry::find(const std::string& name) const {
  auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : &it->second;
}

const Command* CommandRegistry::bound_to(const Shortcut& chord) const {
  for (const auto& [name, c] : commands_)
    for (const Shortcut& s : c.shortcuts)
      if (s == chord) return &c;
  return nullptr;
}

const Command* CommandRegistry::bound_to_enabled(const Shortcut& chord) const {
  for (const auto& [name, c] : commands_)
    for (const Shortcut& s : c.shortcuts)
      if (s == chord && (!c.enabled || c.enabled())) return &c;
  return nullptr;
}

std::string CommandRegistry::label_with_shortcut(const std::string& text, const std::string& name) const {
  const Command* c = find(name);
  if (!c || c->shortcuts.empty()) return text;
  return text + " (" + gui::shortcut_text(c->shortcuts.front()) + ")";
}

bool CommandRegistry::is_enabled(const std::string& name) const {
  const Command* c = find(name);
  return c && (!c->enabled || c->enabled());
}

bool CommandRegistry::run(const std::string& name, const std::string& arg) {
  if (!is_enabled(name)) return false;
  find(name)->run(arg);
  return true;
}

std::vector<std::pair<std::string, std::string>> split_script(const std::string& script) {
  std::vector<std::pair<std::string, std::string>> steps;
  std::size_t start = 0;
  while (start <= script.size()) {
    auto end = script.find(';', start);
    if (end == std::string::npos) end = script.size();
    std::string step = trim(script.substr(start, end - start));
    if (!step.empty()) {
      auto space = step.find_first_of(" \t");
      if (space == std::string::npos) steps.emplace_back(step, "");
      else steps.emplace_back(step.substr(0, space), trim(step.substr(space)));
    }
    start = end + 1;
  }
  return steps;
}

std::vector<std::string> CommandRegistry::run_script(const std::string& script) {
  std::vector<std::string> failed;
  for (const auto& [name, arg] : split_script(script))
    if (!run(name, arg)) failed.push_back(name);
  return failed;
}

}  // namespace mien::gui
