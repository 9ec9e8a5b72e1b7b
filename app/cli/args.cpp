#include "cli/args.h"
#include "cli/common.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mien::cli {

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

ArgParser& ArgParser::option(const std::string& name, const std::string& value_name,
                             const std::string& help, const std::string& short_name) {
  specs_.push_back({name, short_name, value_name, help, true});
  return *this;
}

ArgParser& ArgParser::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, {}, {}, help, false});
  return *this;
}

ArgParser& ArgParser::positionals(const std::string& name, std::size_t min, std::size_t max,
                                  const std::string& help) {
  positional_name_ = name;
  positional_min_ = min;
  positional_max_ = max;
  positional_help_ = help;
  return *this;
}

ArgParser& ArgParser::epilog(const std::string& text) {
  epilog_ = text;
  return *this;
}

const ArgParser::Spec* ArgParser::find(const std::string& word) const {
  for (const auto& s : specs_) {
    if (word == "--" + s.name) return &s;
    if (!s.short_name.empty() && word == "-" + s.short_name) return &s;
  }
  return nullptr;
}

std::string ArgParser::usage() const {
  std::ostringstream out;
  out << "usage: mien " << command_ << " [options]";
  if (!positional_name_.empty()) out << " " << positional_name_;
  out << "\n\n" << summary_ << "\n\n";
  if (!positional_name_.empty()) out << "  " << positional_name_ << "\n      " << positional_help_ << "\n";
  for (const auto& s : specs_) {
    out << "  ";
    if (!s.short_name.empty()) out << "-" << s.short_name << ", ";
    out << "--" << s.name;
    if (s.takes_value) out << " " << s.value_name;
    out << "\n      " << s.help << "\n";
  }
  out << "  --help\n      show this help and exit\n";
  if (!epilog_.empty()) out << "\n" << epilog_ << "\n";
  return out.str();
}

bool ArgParser::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string word = args[i];
    if (word == "--help" || word == "-h") {
      std::fputs(usage().c_str(), stdout);
      return false;
    }
    if (word.size() > 1 && word[0] == '-' && !(word.size() > 1 && (std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.'))) {
      std::optional<std::string> inline_value;
      if (const auto eq = word.find('='); word.rfind("--", 0) == 0 && eq != std::string::npos) {
        inline_value = word.substr(eq + 1);
        word = word.substr(0, eq);
      }
      const Spec* spec = find(word);
      if (!spec) throw UsageError("unknown option '" + word + "' (see mien " + command_ + " --help)");
      if (!spec->takes_value) {
        if (inline_value) throw UsageError("option " + word + " takes no value");
        values_[spec->name] = "1";
        continue;
      }
      if (inline_value) {
        values_[spec->name] = *inline_value;
      } else {
        if (i + 1 >= args.size()) throw UsageError("option " + word + " needs a value (" + spec->value_name + ")");
        values_[spec->name] = args[++i];
      }
      continue;
    }
    positional_.push_back(word);
  }
  if (positional_.size() < positional_min_ || positional_.size() > positional_max_) {
    if (positional_max_ == 0)
      throw UsageError("unexpected argument '" + positional_.front() + "' (see mien " + command_ + " --help)");
    throw UsageError("expected " + (positional_min_ == positional_max_ ? std::to_string(positional_min_)
                                                                        : std::to_string(positional_min_) + " to " + std::to_string(positional_max_)) +
                     " " + positional_name_ + ", got " + std::to_string(positional_.size()));
  }
  return true;
}

std::optional<std::string> ArgParser::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string ArgParser::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::string ArgParser::required(const std::string& name) const {
  const auto v = value(name);
  if (!v) throw UsageError("missing required option --" + name + " (see mien " + command_ + " --help)");
  return *v;
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }

int ArgParser::int_value(const std::string& name, int fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  std::size_t used = 0;
  int result = 0;
  try {
    result = std::stoi(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size()) throw UsageError("--" + name + ": expected an integer, got '" + *v + "'");
  return result;
}

double ArgParser::double_value(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  std::size_t used = 0;
  double result = 0;
  try {
    result = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size() || !std::isfinite(result))
    throw UsageError("--" + name + ": expected a number, got '" + *v + "'");
  return result;
}

}  // namespace mien::cli
