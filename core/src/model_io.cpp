// Model files: JSON with a format version and the emotion order written out. See model.h.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/model.h"
#include "mien/model_additive.h"
#include "mien/model_rbf.h"
#include "mien/paths.h"

namespace mien {
namespace {

constexpr int kModelVersion = 1;

/// JSON laid out for people and for diffs: objects indented, a list of numbers or
/// strings on one line, a list of lists one row per line (a weight row = one line).
void write_readable(std::ostringstream& out, const nlohmann::json& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object() && !j.empty()) {
    // The identifying fields first at the top level, so `head` shows what a file is.
    std::vector<std::string> keys;
    if (indent == 0)
      for (const char* k : {"format", "version", "kind", "emotions", "schema", "sigma", "training"})
        if (j.contains(k)) keys.push_back(k);
    for (auto it = j.begin(); it != j.end(); ++it)
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    out << "{\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
      out << inner << nlohmann::json(keys[i]).dump() << ": ";
      write_readable(out, j[keys[i]], indent + 2);
      out << (i + 1 < keys.size() ? ",\n" : "\n");
    }
    out << pad << "}";
  } else if (j.is_array() && !j.empty() && (j.front().is_array() || j.front().is_object())) {
    out << "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << inner;
      if (j[i].is_object()) write_readable(out, j[i], indent + 2);
      else out << j[i].dump();
      out << (i + 1 < j.size() ? ",\n" : "\n");
    }
    out << pad << "]";
  } else {
    out << j.dump();
  }
}

}  // namespace

std::unique_ptr<ExpressionModel> model_from_json(const nlohmann::json& j) {
  try {
    if (!j.is_object()) throw DataError("expected a JSON object");
    if (!j.contains("format") || j["format"] != "mien-model")
      throw DataError("\"format\" is not \"mien-model\" (not a mien model file)");
    if (!j.contains("version") || !j["version"].is_number_integer())
      throw DataError("missing integer \"version\"");
    if (j["version"].get<int>() != kModelVersion)
      throw DataError("model file version " + j["version"].dump() + " is not supported (this mien reads version " +
                      std::to_string(kModelVersion) + ")");
    const nlohmann::json expected_emotions(std::vector<std::string>(kEmotionNames.begin(), kEmotionNames.end()));
    if (!j.contains("emotions") || j["emotions"] != expected_emotions)
      throw DataError("\"emotions\" must be " + expected_emotions.dump() + " (mien's emotion order is binding), got " +
                      (j.contains("emotions") ? j["emotions"].dump() : std::string("nothing")));
    if (j.contains("schema") && j["schema"] != Schema::fcp30().name())
      throw DataError("\"schema\" is " + j["schema"].dump() + ", expected \"" + Schema::fcp30().name() + "\"");
    if (!j.contains("kind") || !j["kind"].is_string()) throw DataError("missing \"kind\"");
    const std::string kind = j["kind"].get<std::string>();
    if (kind == model_kind::rbn1 || kind == model_kind::rbn2) return RbfModel::from_json(j);
    if (kind == AdditiveModel::kKind) return AdditiveModel::from_json(j);
    throw DataError("unknown model kind \"" + kind + "\"");
  } catch (const nlohmann::json::exception& e) {
    throw DataError(std::string("malformed model: ") + e.what());
  }
}

std::unique_ptr<ExpressionModel> load_model(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw FileError(path.string(), std::string("not valid JSON (truncated or corrupt?): ") + e.what());
  }
  try {
    return model_from_json(j);
  } catch (const DataError& e) {
    throw FileError(path.string(), e.what());
  }
}

void save_model(const std::filesystem::path& path, const ExpressionModel& model) {
  std::ostringstream out;
  write_readable(out, model.to_json(), 0);
  out << "\n";
  write_file_atomically(path, out.str());
}

}  // namespace mien
