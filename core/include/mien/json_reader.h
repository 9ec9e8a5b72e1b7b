#pragma once
// The one way mien reads JSON files (annotations, training sets, models, the schema,
// the app's documents). Two promises:
//  - Bounded: the size and the nesting depth are checked on the raw text, before the
//    JSON library builds anything, so a hostile file (70,000 nested brackets, 5 MB of
//    unclosed ones) is refused in one pass instead of exhausting the stack or memory.
//  - Checked access: a JsonValue knows its file and its place in it ("weights[3][5]"),
//    and every read says what it wants (a finite number in a range, an integer that
//    fits, a string), so messages name the file and the field and never print or copy
//    an unchecked value (printing a value walks it recursively).
// Errors are FileError("<file>: <place>: <problem>").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mien {

struct JsonLimits {
  std::uint64_t max_bytes;
  int max_depth;  ///< arrays and objects nested inside each other, the outermost counts 1
};

/// Annotations, the schema, the app's small files: a 189-point annotation is 10 KB.
inline constexpr JsonLimits kSmallJsonLimits{16u << 20, 32};
/// Models and training sets: 10,000 samples of 60 numbers are about 13 MB of text.
inline constexpr JsonLimits kLargeJsonLimits{256u << 20, 32};

/// Nesting depth of `text` (brackets inside strings do not count). Stops counting and
/// returns as soon as `stop_above` is exceeded. No recursion, no allocation.
int json_nesting_depth(std::string_view text, int stop_above);

/// Parses `text` read from `file` after the size and depth checks. FileError naming the
/// file and the limit, or the line and column of a syntax error (without the JSON
/// library's "[json.exception...]" prefix).
nlohmann::json parse_json(std::string_view text, const std::string& file, const JsonLimits& limits);

/// Reads and parses a file; the size is checked on the file before it is read.
nlohmann::json read_json_file(const std::filesystem::path& path, const JsonLimits& limits);

/// A value inside a parsed document, with its file and place for messages. Cheap to
/// copy (a reference and two strings); the document must outlive it.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::string file, std::string place = {});

  const nlohmann::json& raw() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }

  [[noreturn]] void fail(const std::string& problem) const;

  /// "an object", "a list", "a string", "a number", "true/false", "null".
  std::string type_name() const;

  bool is_object() const { return value_->is_object(); }
  bool is_array() const { return value_->is_array(); }
  bool is_string() const { return value_->is_string(); }
  bool is_null() const { return value_->is_null(); }

  /// Requires an object (fails otherwise). has(): the key is present and not null.
  JsonValue& expect_object();
  bool has(const std::string& key) const;
  /// The member; fails with "missing \"key\"" when absent (or not an object).
  JsonValue operator[](const std::string& key) const;
  /// The member, or nothing when absent or null.
  std::optional<JsonValue> optional(const std::string& key) const;

  /// Requires a list; with `count`, of exactly that many entries.
  JsonValue& expect_array(std::optional<std::size_t> count = std::nullopt);
  std::size_t size() const;  ///< of a list (fails otherwise)
  JsonValue at(std::size_t index) const;

  /// A finite number within [min, max]; the message names the range.
  double number(double min, double max) const;
  /// An integer within [min, max], checked on the 64-bit value before any narrowing
  /// (4294967297 is not 1).
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  std::string string() const;
  /// The string, which must equal `expected` (the message quotes both, shortened).
  void expect_string(std::string_view expected) const;
  /// A list of `count` (any count when nullopt) finite numbers within [min, max].
  std::vector<double> numbers(std::optional<std::size_t> count, double min, double max) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string place_;
};

/// A string from a file shortened for a message ('abc...'), control characters shown as '?'.
std::string quote_for_message(std::string_view text);

}  // namespace mien
