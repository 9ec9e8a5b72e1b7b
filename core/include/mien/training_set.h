#pragma once
// Training sets: subjects, each a neutral annotation and expressive annotations
// labelled with an emotion vector; plus "derived" samples given directly as normalized
// displacements (how the bundled default set carries numbers measured from, or
// authored against, real faces without shipping anyone's photo).
//
// File (JSON, paths relative to the file):
// {
//   "format": "mien-trainingset", "version": 1,
//   "emotions": ["happy","sad","angry","fear","surprised","disgusted"],
//   "schema": "fcp30",
//   "description": "...", "provenance": "...",
//   "subjects": [
//     { "id": "anna", "neutral": "anna/neutral.json",        // or an inline annotation
//       "expressive": [ { "annotation": "anna/happy.json", "emotion": [1,0,0,0,0,0] } ] }
//   ],
//   "samples": [
//     { "emotion": [0.6,0,0,0,0,0], "displacement": [60 numbers, normalized units],
//       "origin": "measured" | "authored", "note": "how it was made" }
//   ]
// }

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mien/annotation.h"
#include "mien/types.h"

namespace mien {

struct ExpressiveEntry {
  std::filesystem::path annotation_path;  ///< as written (relative to the set file); may be empty when inline
  Annotation annotation;
  EmotionVector emotion{};
  bool labelled = false;  ///< false until the user set an emotion vector
};

struct Subject {
  std::string id;
  std::filesystem::path neutral_path;
  Annotation neutral;
  std::vector<ExpressiveEntry> expressive;
};

struct DerivedSample {
  EmotionVector emotion{};
  std::vector<double> displacement;  ///< 2 * schema size, normalized units, expressive - neutral
  std::string origin;                ///< "measured" or "authored"
  std::string note;
};

/// One (input, output) pair for model training.
struct TrainingSample {
  EmotionVector emotion{};
  std::vector<double> displacement;  ///< normalized units (not standardized)
  std::string source;                ///< e.g. "anna/happy.json" or "samples[3] (authored)"
  /// How the displacement was made: "annotated" (a subject's photos), or a derived
  /// sample's origin ("measured", "authored"). Model files count their samples by it.
  std::string origin = "annotated";
};

struct TrainingSet {
  std::string description;
  std::string provenance;
  std::vector<Subject> subjects;
  std::vector<DerivedSample> samples;
  /// The file this set was read from (read_training_set fills it); only used to name
  /// the file in messages. Empty for a set built in memory.
  std::filesystem::path file;

  /// Every complete, labelled expressive annotation (against its subject's neutral)
  /// and every derived sample, as displacements. Unlabelled entries are skipped. DataError
  /// naming the file and entry when a labelled entry or its subject's neutral is
  /// incomplete, or a face frame is degenerate, e.g.
  /// "set.json: subjects[2].expressive[0]: annotation has 12 of 30 points (subject \"anna\")".
  std::vector<TrainingSample> training_samples(const Schema& schema = Schema::fcp30()) const;
};

/// FileError naming the file (and the JSON pointer of the bad entry) on any problem.
TrainingSet read_training_set(const std::filesystem::path& path, const Schema& schema = Schema::fcp30());
/// read_training_set's parser on text in memory (read_training_set reads the file and
/// calls it). `path` names the set in messages and is the folder its annotation paths
/// are relative to (those files are read from disk, as for a set on disk).
TrainingSet parse_training_set(const std::string& text, const std::filesystem::path& path,
                               const Schema& schema = Schema::fcp30());
/// Atomic. Annotations referenced by path are written beside the set when `write_annotations`.
void write_training_set(const std::filesystem::path& path, const TrainingSet& set,
                        bool write_annotations = true);

}  // namespace mien
