#pragma once
// What the Train panel's Model section says about the training samples: the paper's
// sigma range (the min and max distance between distinct inputs) and the groups of
// samples that share a label. Both are quadratic in the number of samples, so they are
// kept between frames and recomputed only when the samples' labels change: with 3,000
// samples they cost the panel every frame otherwise.

#include <optional>
#include <utility>
#include <vector>

#include "mien/duplicate_samples.h"
#include "mien/training_set.h"

namespace mien::gui {

struct SampleSummary {
  std::optional<std::pair<double, double>> distance_range;  ///< nothing for fewer than two distinct inputs
  std::vector<DuplicateGroup> duplicates;
};

class SampleSummaryCache {
 public:
  /// The summary of `samples`, from the last call's when their labels and origins are
  /// the same (the displacements do not enter the summary).
  const SampleSummary& get(const std::vector<TrainingSample>& samples);
  /// How many times the summary was computed (for tests).
  int computations() const { return computations_; }

 private:
  struct Key {
    EmotionVector emotion{};
    bool annotated = false;
    bool operator==(const Key&) const = default;
  };
  std::vector<Key> key_;
  bool valid_ = false;
  SampleSummary summary_;
  int computations_ = 0;
};

}  // namespace mien::gui
