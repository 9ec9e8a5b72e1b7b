#include "mien/training_set.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/paths.h"
#include "annotation_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace mien {
namespace {

constexpr const char* kFormat = "mien-trainingset";

struct SetReader {
  fs::path file;
  fs::path dir;  // paths in the set are relative to it
  const Schema& schema;

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw FileError(file.string(), where.empty() ? problem : where + ": " + problem);
  }

  EmotionVector emotion(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != kEmotionCount)
      fail(where, "\"emotion\" must be a list of 6 numbers (" + std::string(kEmotionNames[0]) + ", ..., " +
                      std::string(kEmotionNames[kEmotionCount - 1]) + ")");
    EmotionVector e{};
    for (std::size_t i = 0; i < kEmotionCount; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
        fail(where, "\"emotion\"[" + std::to_string(i) + "] is not a finite number");
      e[i] = v[i].get<double>();
    }
    return e;
  }

  /// An annotation given by path (relative to the set) or inline.
  Annotation annotation(const json& v, const std::string& where, fs::path& path_out) const {
    if (v.is_string()) {
      path_out = v.get<std::string>();
      if (path_out.empty()) fail(where, "empty annotation path");
      const fs::path resolved = path_out.is_absolute() ? path_out : dir / path_out;
      try {
        return read_annotation(resolved, schema);
      } catch (const FileError& e) {
        fail(where, e.what());
      }
    }
    if (v.is_object()) {
      path_out.clear();
      detail::AnnotationJson a = detail::annotation_from_json(v, file.string(), where, false);
      if (!a.schema.empty() && a.schema != schema.name())
        fail(where, "annotation uses schema \"" + a.schema + "\", expected \"" + schema.name() + "\"");
      if (a.annotation.points.size() > schema.size())
        fail(where, "annotation has " + std::to_string(a.annotation.points.size()) + " points; the schema has " +
                        std::to_string(schema.size()));
      return a.annotation;
    }
    fail(where, "expected an annotation path or an inline annotation object");
  }

  std::string string_or_empty(const json& object, const char* key, const std::string& where) const {
    if (!object.contains(key) || object[key].is_null()) return {};
    if (!object[key].is_string()) fail(where, std::string("\"") + key + "\" must be a string");
    return object[key].get<std::string>();
  }
};

json emotion_json(const EmotionVector& e) { return json(std::vector<double>(e.begin(), e.end())); }

}  // namespace

TrainingSet read_training_set(const fs::path& path, const Schema& schema) {
  const SetReader r{path, path.parent_path(), schema};
  json doc;
  try {
    doc = json::parse(read_file(path));
  } catch (const json::exception& e) {
    r.fail("", std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object()) r.fail("", "expected a JSON object");
  if (r.string_or_empty(doc, "format", "") != kFormat) r.fail("", "\"format\" is not \"mien-trainingset\"");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != 1)
    r.fail("", "unsupported or missing \"version\" (this build reads version 1)");
  if (doc.contains("emotions")) {
    const json& names = doc["emotions"];
    if (!names.is_array() || names.size() != kEmotionCount) r.fail("emotions", "expected the 6 emotion names");
    for (std::size_t i = 0; i < kEmotionCount; ++i)
      if (!names[i].is_string() || names[i].get<std::string>() != kEmotionNames[i])
        r.fail("emotions[" + std::to_string(i) + "]",
               "expected \"" + std::string(kEmotionNames[i]) + "\" (mien's emotion order is binding)");
  }
  if (const std::string s = r.string_or_empty(doc, "schema", ""); !s.empty() && s != schema.name())
    r.fail("schema", "set uses schema \"" + s + "\", expected \"" + schema.name() + "\"");

  TrainingSet set;
  set.file = path;
  set.description = r.string_or_empty(doc, "description", "");
  set.provenance = r.string_or_empty(doc, "provenance", "");

  if (doc.contains("subjects")) {
    const json& subjects = doc["subjects"];
    if (!subjects.is_array()) r.fail("subjects", "must be a list");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < subjects.size(); ++i) {
      const std::string where = "subjects[" + std::to_string(i) + "]";
      const json& s = subjects[i];
      if (!s.is_object()) r.fail(where, "expected an object");
      Subject subject;
      subject.id = r.string_or_empty(s, "id", where);
      if (subject.id.empty()) r.fail(where, "missing \"id\"");
      if (!ids.insert(subject.id).second) r.fail(where, "duplicate id \"" + subject.id + "\"");
      if (!s.contains("neutral")) r.fail(where, "missing \"neutral\"");
      subject.neutral = r.annotation(s["neutral"], where + ".neutral", subject.neutral_path);
      if (s.contains("expressive")) {
        const json& list = s["expressive"];
        if (!list.is_array()) r.fail(where + ".expressive", "must be a list");
        for (std::size_t j = 0; j < list.size(); ++j) {
          const std::string ewhere = where + ".expressive[" + std::to_string(j) + "]";
          const json& e = list[j];
          if (!e.is_object()) r.fail(ewhere, "expected an object");
          ExpressiveEntry entry;
          if (!e.contains("annotation")) r.fail(ewhere, "missing \"annotation\"");
          entry.annotation = r.annotation(e["annotation"], ewhere, entry.annotation_path);
          if (e.contains("emotion") && !e["emotion"].is_null()) {
            entry.emotion = r.emotion(e["emotion"], ewhere);
            entry.labelled = true;
          }
          subject.expressive.push_back(std::move(entry));
        }
      }
      set.subjects.push_back(std::move(subject));
    }
  }

  if (doc.contains("samples")) {
    const json& samples = doc["samples"];
    if (!samples.is_array()) r.fail("samples", "must be a list");
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::string where = "samples[" + std::to_string(i) + "]";
      const json& s = samples[i];
      if (!s.is_object()) r.fail(where, "expected an object");
      DerivedSample d;
      if (!s.contains("emotion")) r.fail(where, "missing \"emotion\"");
      d.emotion = r.emotion(s["emotion"], where);
      const std::size_t n = 2 * schema.size();
      if (!s.contains("displacement") || !s["displacement"].is_array() || s["displacement"].size() != n)
        r.fail(where, "\"displacement\" must be a list of " + std::to_string(n) + " numbers" +
                          (s.contains("displacement") && s["displacement"].is_array()
                               ? " (got " + std::to_string(s["displacement"].size()) + ")"
                               : ""));
      for (std::size_t k = 0; k < n; ++k) {
        const json& v = s["displacement"][k];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          r.fail(where, "\"displacement\"[" + std::to_string(k) + "] is not a finite number");
        d.displacement.push_back(v.get<double>());
      }
      d.origin = r.string_or_empty(s, "origin", where);
      if (d.origin != "measured" && d.origin != "authored")
        r.fail(where, "\"origin\" must be \"measured\" or \"authored\"");
      d.note = r.string_or_empty(s, "note", where);
      set.samples.push_back(std::move(d));
    }
  }
  return set;
}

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
  auto annotation_ref = [&](const fs::path& rel, const Annotation& a) -> nlohmann::ordered_json {
    if (rel.empty()) return detail::annotation_to_json(a.points, schema, a.image);
    if (write_annotations) {
      const fs::path target = rel.is_absolute() ? rel : dir / rel;
      std::error_code ec;
      if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
      if (ec) throw FileError(target.string(), "cannot create its directory: " + ec.message());
      write_annotation(target, a);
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
