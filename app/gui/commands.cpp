#include "gui/commands.h"

namespace mien::gui {
namespace {

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(" \t\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

void CommandRegistry::add(Command c) {
  std::string name = c.name;
  commands_[name] = std::move(c);
}

const Command* CommandRegistry::find(const std::string& name) const {
  auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : &it->second;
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
