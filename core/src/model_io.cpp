// Model files: JSON with a format version and the emotion order written out. See model.h.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/model.h"
#include "mien/model_additive.h"
#include "mien/model_rbf.h"
#include "mien/paths.h"

namespace mien {
namespace {

constexpr int kModelVersion = 1;
// No facial expression moves a landmark by more than about one eye distance (training
// refuses samples over 2 base); a model past this at the ends of the sliders' range is
// corrupt or was edited by hand.
constexpr double kMaxModelOutput = 20.0;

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

/// Every field was in range, but the combination may still not be a face: the model is
/// evaluated where it was trained (each slider alone at 0.5 and 1, and all six at 1)
/// and refused when a point would move further than no face can (kMaxModelOutput
/// base), or not to a finite place. Not past 1: there the networks extrapolate, and
/// the bundled rbn1 (sigma 0.5) already moves a point by 49 base at happy=-1 and 403
/// base at happy=2, so a check there would refuse a model the project ships.
void check_model_outputs(const ExpressionModel& model, const std::string& file) {
  std::vector<EmotionVector> probes;
  EmotionVector all{};
  all.fill(1.0);
  probes.push_back(all);
  for (std::size_t e = 0; e < kEmotionCount; ++e)
    for (double v : {0.5, 1.0}) {
      EmotionVector x{};
      x[e] = v;
      probes.push_back(x);
    }
  std::vector<double> out(model.output_size());
  for (const EmotionVector& x : probes) {
    model.displacement(x, out.data());
    for (std::size_t c = 0; c < out.size(); ++c)
      if (!std::isfinite(out[c]) || std::abs(out[c]) > kMaxModelOutput) {
        std::ostringstream s;
        s << "the model moves point " << c / 2 << (c % 2 ? " (y)" : " (x)") << " by " << out[c] << " base at "
          << format_emotion(x) << "; more than " << kMaxModelOutput
          << " base (eye distances) is not a face (corrupt weights?)";
        throw FileError(file, s.str());
      }
  }
}

}  // namespace

std::unique_ptr<ExpressionModel> model_from_json(const nlohmann::json& j, const std::string& file) {
  JsonValue top(j, file);
  top.expect_object();
  if (!top.has("format") || !top["format"].is_string() || top["format"].string() != "mien-model")
    top.fail("\"format\" is not \"mien-model\" (not a mien model file)");
  if (const std::int64_t v = top["version"].integer(std::numeric_limits<std::int64_t>::min(),
                                                    std::numeric_limits<std::int64_t>::max());
      v != kModelVersion)
    top["version"].fail("model file version " + std::to_string(v) + " is not supported (this mien reads version " +
                        std::to_string(kModelVersion) + ")");
  {
    JsonValue emotions = top["emotions"];
    emotions.expect_array(kEmotionCount);
    for (std::size_t i = 0; i < kEmotionCount; ++i)
      if (!emotions.at(i).is_string() || emotions.at(i).string() != kEmotionNames[i])
        emotions.at(i).fail("expected \"" + std::string(kEmotionNames[i]) + "\" (mien's emotion order is binding)");
  }
  if (const auto schema = top.optional("schema")) schema->expect_string(Schema::fcp30().name());
  const std::string kind = top["kind"].string();
  std::unique_ptr<ExpressionModel> model;
  if (kind == model_kind::rbn1 || kind == model_kind::rbn2) model = RbfModel::from_json(j, file);
  else if (kind == AdditiveModel::kKind) model = AdditiveModel::from_json(j, file);
  else top["kind"].fail("unknown model kind " + quote_for_message(kind) + " (expected rbn1, rbn2 or additive)");
  check_model_outputs(*model, file);
  return model;
}

std::unique_ptr<ExpressionModel> load_model(const std::filesystem::path& path) {
  return model_from_json(read_json_file(path, kLargeJsonLimits), path.string());
}

std::unique_ptr<ExpressionModel> parse_model(const std::string& text, const std::string& name) {
  return model_from_json(parse_json(text, name, kLargeJsonLimits), name);
}

void save_model(const std::filesystem::path& path, const ExpressionModel& model) {
  std::ostringstream out;
  write_readable(out, model.to_json(), 0);
  out << "\n";
  write_file_atomically(path, out.str());
}

}  // namespace mien
