#include "mien/json_reader.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <system_error>

#include "mien/error.h"
#include "mien/paths.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace mien {
namespace {

std::string mib(std::uint64_t bytes) {
  std::ostringstream s;
  s << (static_cast<double>(bytes) / (1024.0 * 1024.0)) << " MiB";
  return s.str();
}

void check_size(std::uint64_t size, const std::string& file, const JsonLimits& limits) {
  if (size > limits.max_bytes)
    throw FileError(file, "is " + mib(size) + "; a JSON file of this kind is limited to " + mib(limits.max_bytes));
}

/// The JSON library's message without its "[json.exception.parse_error.101] " prefix.
std::string plain_message(const json::exception& e) {
  std::string m = e.what();
  if (!m.empty() && m.front() == '[') {
    if (const auto close = m.find("] "); close != std::string::npos) m.erase(0, close + 2);
  }
  return m;
}

// Numbers in messages: enough digits to tell 1.0000001 from 1, no more.
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

int json_nesting_depth(std::string_view text, int stop_above) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) {
        deepest = depth;
        if (deepest > stop_above) return deepest;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

json parse_json(std::string_view text, const std::string& file, const JsonLimits& limits) {
  check_size(text.size(), file, limits);
  if (json_nesting_depth(text, limits.max_depth) > limits.max_depth)
    throw FileError(file, "nested deeper than " + std::to_string(limits.max_depth) +
                              " levels of lists and objects (mien's limit; not a mien file)");
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    throw FileError(file, "not valid JSON (truncated or corrupt?): " + plain_message(e));
  }
}

json read_json_file(const fs::path& path, const JsonLimits& limits) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    const auto size = fs::file_size(path, ec);
    if (!ec) check_size(size, path.string(), limits);
  }
  return parse_json(read_file(path), path.string(), limits);
}

std::string quote_for_message(std::string_view text) {
  constexpr std::size_t kMaxShown = 40;
  std::string out;
  for (const char c : text.substr(0, kMaxShown)) out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  return "'" + out + (text.size() > kMaxShown ? "...'" : "'");
}

// ---- JsonValue --------------------------------------------------------------------

JsonValue::JsonValue(const json& value, std::string file, std::string place)
    : value_(&value), file_(std::move(file)), place_(std::move(place)) {}

void JsonValue::fail(const std::string& problem) const {
  throw FileError(file_, place_.empty() ? problem : place_ + ": " + problem);
}

std::string JsonValue::type_name() const {
  switch (value_->type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "a list";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "true/false";
    case json::value_t::null: return "null";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

JsonValue& JsonValue::expect_object() {
  if (!value_->is_object()) fail("expected an object, got " + type_name());
  return *this;
}

bool JsonValue::has(const std::string& key) const {
  if (!value_->is_object()) return false;
  const auto it = value_->find(key);
  return it != value_->end() && !it->is_null();
}

JsonValue JsonValue::operator[](const std::string& key) const {
  if (!value_->is_object()) fail("expected an object, got " + type_name());
  const auto it = value_->find(key);
  if (it == value_->end()) fail("missing \"" + key + "\"");
  return JsonValue(*it, file_, place_.empty() ? key : place_ + "." + key);
}

std::optional<JsonValue> JsonValue::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

JsonValue& JsonValue::expect_array(std::optional<std::size_t> count) {
  if (!value_->is_array()) fail("expected a list, got " + type_name());
  if (count && value_->size() != *count)
    fail("expected a list of " + std::to_string(*count) + ", got " + std::to_string(value_->size()) + " entries");
  return *this;
}

std::size_t JsonValue::size() const {
  if (!value_->is_array()) fail("expected a list, got " + type_name());
  return value_->size();
}

JsonValue JsonValue::at(std::size_t index) const {
  if (!value_->is_array()) fail("expected a list, got " + type_name());
  if (index >= value_->size()) fail("has no entry " + std::to_string(index));
  return JsonValue((*value_)[index], file_, (place_.empty() ? std::string("[") : place_ + "[") +
                                                std::to_string(index) + "]");
}

double JsonValue::number(double min, double max) const {
  if (!value_->is_number()) fail("expected a number, got " + type_name());
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("is not a finite number");
  if (v < min || v > max)
    fail("is " + number_text(v) + ", outside [" + number_text(min) + ", " + number_text(max) + "]");
  return v;
}

std::int64_t JsonValue::integer(std::int64_t min, std::int64_t max) const {
  if (!value_->is_number_integer()) fail("expected an integer, got " + (value_->is_number() ? std::string("a fraction") : type_name()));
  const auto range = "outside " + std::to_string(min) + ".." + std::to_string(max);
  if (value_->is_number_unsigned()) {
    const std::uint64_t u = value_->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ||
        static_cast<std::int64_t>(u) > max || static_cast<std::int64_t>(u) < min)
      fail("is " + std::to_string(u) + ", " + range);
    return static_cast<std::int64_t>(u);
  }
  const std::int64_t v = value_->get<std::int64_t>();
  if (v < min || v > max) fail("is " + std::to_string(v) + ", " + range);
  return v;
}

std::string JsonValue::string() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name());
  return value_->get<std::string>();
}

void JsonValue::expect_string(std::string_view expected) const {
  const std::string s = string();
  if (s != expected) fail("is " + quote_for_message(s) + ", expected \"" + std::string(expected) + "\"");
}

std::vector<double> JsonValue::numbers(std::optional<std::size_t> count, double min, double max) const {
  JsonValue list = *this;
  list.expect_array(count);
  std::vector<double> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list.at(i).number(min, max));
  return out;
}

}  // namespace mien
