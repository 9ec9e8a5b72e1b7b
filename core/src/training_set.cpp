#include "mien/training_set.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/json_reader.h"
#include "mien/paths.h"
#include "annotation_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace mien {
namespace {

constexpr const char* kFormat = "mien-trainingset";
// Displacements (base units) a file may hold at all; training_samples() then refuses
// anything over kMaxPlausibleDisplacement with the point named.
constexpr double kMaxStoredDisplacement = 1e3;

struct SetReader {
  fs::path file;
  fs::path dir;  // paths in the set are relative to it
  const Schema& schema;

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw FileError(file.string(), where.empty() ? problem : where + ": " + problem);
  }

  /// Six slider values, each inside the sliders' range (emotion.h): a set that says
  /// happy=1e308 would train a model that no later synth can use.
  EmotionVector emotion(const JsonValue& v) const {
    const std::vector<double> values = v.numbers(kEmotionCount, kEmotionRange.min, kEmotionRange.max);
    EmotionVector e{};
    std::copy(values.begin(), values.end(), e.begin());
    return e;
  }

  /// An annotation given by path (relative to the set) or inline.
  Annotation annotation(const JsonValue& v, fs::path& path_out) const {
    if (v.is_string()) {
      path_out = v.string();
      if (path_out.empty()) v.fail("empty annotation path");
      const fs::path resolved = path_out.is_absolute() ? path_out : dir / path_out;
      try {
        return read_annotation(resolved, schema);
      } catch (const FileError& e) {
        v.fail(e.what());
      }
    }
    if (v.is_object()) {
      path_out.clear();
      detail::AnnotationJson a = detail::annotation_from_json(v.raw(), file.string(), v.place(), false);
      if (!a.schema.empty() && a.schema != schema.name())
        v.fail("annotation uses schema " + quote_for_message(a.schema) + ", expected \"" + schema.name() + "\"");
      if (a.annotation.points.size() > schema.size())
        v.fail("annotation has " + std::to_string(a.annotation.points.size()) + " points; the schema has " +
               std::to_string(schema.size()));
      return a.annotation;
    }
    v.fail("expected an annotation path or an inline annotation object, got " + v.type_name());
  }

  static std::string string_or_empty(const JsonValue& object, const char* key) {
    const auto v = object.optional(key);
    return v ? v->string() : std::string();
  }
};

json emotion_json(const EmotionVector& e) { return json(std::vector<double>(e.begin(), e.end())); }

TrainingSet parse_set_document(const json& doc, const fs::path& path, const Schema& schema);

}  // namespace

TrainingSet read_training_set(const fs::path& path, const Schema& schema) {
  // The size is checked on the file before it is read (read_json_file's promise).
  return parse_set_document(read_json_file(path, kLargeJsonLimits), path, schema);
}

TrainingSet parse_training_set(const std::string& text, const fs::path& path, const Schema& schema) {
  return parse_set_document(parse_json(text, path.string(), kLargeJsonLimits), path, schema);
}

namespace {

TrainingSet parse_set_document(const json& doc, const fs::path& path, const Schema& schema) {
  const SetReader r{path, path.parent_path(), schema};
  JsonValue top(doc, path.string());
  top.expect_object();
  top["format"].expect_string(kFormat);
  top["version"].integer(1, 1);
  if (const auto names = top.optional("emotions")) {
    JsonValue list = *names;
    list.expect_array(kEmotionCount);
    for (std::size_t i = 0; i < kEmotionCount; ++i)
      if (list.at(i).string() != kEmotionNames[i])
        list.at(i).fail("expected \"" + std::string(kEmotionNames[i]) + "\" (mien's emotion order is binding)");
  }
  if (const std::string s = SetReader::string_or_empty(top, "schema"); !s.empty() && s != schema.name())
    r.fail("schema", "set uses schema " + quote_for_message(s) + ", expected \"" + schema.name() + "\"");

  TrainingSet set;
  set.file = path;
  set.description = SetReader::string_or_empty(top, "description");
  set.provenance = SetReader::string_or_empty(top, "provenance");

  if (const auto subjects_value = top.optional("subjects")) {
    JsonValue subjects = *subjects_value;
    subjects.expect_array();
    std::set<std::string> ids;
    for (std::size_t i = 0; i < subjects.size(); ++i) {
      JsonValue s = subjects.at(i);
      s.expect_object();
      Subject subject;
      subject.id = SetReader::string_or_empty(s, "id");
      if (subject.id.empty()) s.fail("missing \"id\"");
      if (!ids.insert(subject.id).second) s.fail("duplicate id " + quote_for_message(subject.id));
      subject.neutral = r.annotation(s["neutral"], subject.neutral_path);
      if (const auto list_value = s.optional("expressive")) {
        JsonValue list = *list_value;
        list.expect_array();
        for (std::size_t j = 0; j < list.size(); ++j) {
          JsonValue e = list.at(j);
          e.expect_object();
          ExpressiveEntry entry;
          entry.annotation = r.annotation(e["annotation"], entry.annotation_path);
          if (const auto emotion = e.optional("emotion")) {
            entry.emotion = r.emotion(*emotion);
            entry.labelled = true;
          }
          subject.expressive.push_back(std::move(entry));
        }
      }
      set.subjects.push_back(std::move(subject));
    }
  }

  if (const auto samples_value = top.optional("samples")) {
    JsonValue samples = *samples_value;
    samples.expect_array();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      JsonValue s = samples.at(i);
      s.expect_object();
      DerivedSample d;
      d.emotion = r.emotion(s["emotion"]);
      // The plausibility bound itself is checked with a clearer message by
      // training_samples(); here only what no expression can hold.
      d.displacement = s["displacement"].numbers(2 * schema.size(), -kMaxStoredDisplacement, kMaxStoredDisplacement);
      d.origin = SetReader::string_or_empty(s, "origin");
      if (d.origin != "measured" && d.origin != "authored")
        s.fail("\"origin\" must be \"measured\" or \"authored\"");
      d.note = SetReader::string_or_empty(s, "note");
      set.samples.push_back(std::move(d));
    }
  }
  return set;
}

}  // namespace

namespace {

/// A real expression moves no landmark by more than about one eye distance; a value of
/// several bases is a wrong annotation or a typo, and would train a model that throws
/// the face off the image. The bound is generous on purpose: the largest
/// authored motion is 0.48 base, the largest measured smile motion 0.4.
constexpr double kMaxPlausibleDisplacement = 2.0;

void check_plausible(const std::vector<double>& displacement, const std::string& where) {
  for (std::size_t c = 0; c < displacement.size(); ++c)
    if (!std::isfinite(displacement[c]) || std::abs(displacement[c]) > kMaxPlausibleDisplacement)
      throw DataError(where + ": displacement of point " + std::to_string(c / 2) + (c % 2 ? " (y)" : " (x)") +
                      " is " + std::to_string(displacement[c]) + " base; more than 2 base (twice the inner-eye-corner distance) is not a "
                      "facial expression");
}

}  // namespace

std::vector<TrainingSample> TrainingSet::training_samples(const Schema& schema) const {
  std::vector<TrainingSample> out;
  const std::size_t n = schema.size();
  const std::string in_file = file.empty() ? std::string() : file.string() + ": ";
  auto count_problem = [n](const Annotation& a) {
    return "annotation has " + std::to_string(a.points.size()) + " of " + std::to_string(n) + " points";
  };
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const Subject& s = subjects[i];
    const std::string subject = "subjects[" + std::to_string(i) + "]";
    const std::string who = s.id.empty() ? std::string() : " (subject \"" + s.id + "\")";
    for (std::size_t j = 0; j < s.expressive.size(); ++j) {
      const ExpressiveEntry& e = s.expressive[j];
      if (!e.labelled) continue;  // the user has not said which emotion it shows yet
      const std::string entry = subject + ".expressive[" + std::to_string(j) + "]";
      if (s.neutral.points.size() != n) throw DataError(in_file + subject + ".neutral: " + count_problem(s.neutral) + who);
      if (e.annotation.points.size() != n) throw DataError(in_file + entry + ": " + count_problem(e.annotation) + who);
      TrainingSample t;
      t.emotion = e.emotion;
      try {
        t.displacement = normalized_displacement(s.neutral.points, e.annotation.points, schema);
      } catch (const DataError& err) {
        throw DataError(in_file + entry + who + ": " + err.what());
      }
      t.source = e.annotation_path.empty() ? entry + " (inline)" : e.annotation_path.generic_string();
      check_plausible(t.displacement, in_file + entry + who);
      out.push_back(std::move(t));
    }
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const DerivedSample& d = samples[k];
    const std::string entry = "samples[" + std::to_string(k) + "]";
    if (d.displacement.size() != 2 * n)
      throw DataError(in_file + entry + ": displacement has " + std::to_string(d.displacement.size()) +
                      " values, expected " + std::to_string(2 * n));
    check_plausible(d.displacement, in_file + entry);
    out.push_back({d.emotion, d.displacement, entry + " (" + d.origin + ")", d.origin});
  }
  return out;
}

void write_training_set(const fs::path& path, const TrainingSet& set, bool write_annotations) {
  const fs::path dir = path.parent_path();
  const std::string schema = Schema::fcp30().name();
  // The file stores every path relative to the file that holds it (the set for its
  // annotations and inline photos, an annotation for its photo), so a folder of a set
  // and its faces can be moved or shared; absolute paths in memory (the app's) are
  // turned relative here. The reader accepts both.
  auto relative_to = [](const fs::path& p, const fs::path& folder) {
    if (p.empty() || !p.is_absolute()) return p;
    std::error_code ec;
    const fs::path base = fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
    const fs::path rel = p.lexically_normal().lexically_relative(base);
    return rel.empty() ? p : rel;
  };
  auto annotation_ref = [&](const fs::path& ref, const Annotation& a) -> nlohmann::ordered_json {
    if (ref.empty()) return detail::annotation_to_json(a.points, schema, relative_to(a.image, dir));
    const fs::path rel = relative_to(ref, dir);
    if (write_annotations) {
      const fs::path target = rel.is_absolute() ? rel : dir / rel;
      std::error_code ec;
      if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
      if (ec) throw FileError(target.string(), "cannot create its directory: " + ec.message());
      write_annotation(target, Annotation{a.points, relative_to(a.image, target.parent_path())});
    }
    return rel.generic_string();
  };

  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = 1;
  doc["emotions"] = std::vector<std::string>(kEmotionNames.begin(), kEmotionNames.end());
  doc["schema"] = schema;
  doc["description"] = set.description;
  doc["provenance"] = set.provenance;
  doc["subjects"] = nlohmann::ordered_json::array();
  for (const Subject& s : set.subjects) {
    nlohmann::ordered_json js;
    js["id"] = s.id;
    js["neutral"] = annotation_ref(s.neutral_path, s.neutral);
    js["expressive"] = nlohmann::ordered_json::array();
    for (const ExpressiveEntry& e : s.expressive) {
      nlohmann::ordered_json je;
      je["annotation"] = annotation_ref(e.annotation_path, e.annotation);
      je["emotion"] = e.labelled ? nlohmann::ordered_json(emotion_json(e.emotion)) : nlohmann::ordered_json();
      js["expressive"].push_back(std::move(je));
    }
    doc["subjects"].push_back(std::move(js));
  }
  doc["samples"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < set.samples.size(); ++k) {
    const DerivedSample& d = set.samples[k];
    // JSON cannot carry NaN (it would be written as null and refused on reading).
    for (double v : d.displacement)
      if (!std::isfinite(v)) throw FileError(path.string(), "cannot write samples[" + std::to_string(k) + "]: non-finite displacement");
    for (double v : d.emotion)
      if (!std::isfinite(v)) throw FileError(path.string(), "cannot write samples[" + std::to_string(k) + "]: non-finite emotion");
    nlohmann::ordered_json jd;
    jd["emotion"] = emotion_json(d.emotion);
    jd["displacement"] = d.displacement;
    jd["origin"] = d.origin;
    jd["note"] = d.note;
    doc["samples"].push_back(std::move(jd));
  }
  write_file_atomically(path, doc.dump(2) + "\n");
}

}  // namespace mien
