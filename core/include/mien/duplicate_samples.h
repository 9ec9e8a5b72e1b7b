#pragma once
// Training samples that share an emotion vector: several photos all labelled happy=1
// (three subjects' smiles), or a photo and a derived sample at the same input. An
// interpolating network cannot give two outputs for one input, so training either
// refuses them (TrainOptions::average_duplicates false: a DataError naming two) or
// combines each group into one sample at that input whose displacement is the members'
// mean: the paper's "mean displacement" over subjects. Every model kind (rbn1, rbn2,
// additive) trains on the combined samples alike (model.cpp train_model).

#include <cstddef>
#include <string>
#include <vector>

#include "mien/training_set.h"
#include "mien/types.h"

namespace mien {

/// Two or more samples with the same (non-neutral) emotion vector.
struct DuplicateGroup {
  EmotionVector emotion{};
  std::vector<std::size_t> members;  ///< indices into the samples, ascending
  std::size_t photos = 0;            ///< members annotated from photos (origin "annotated")
};

/// The groups of samples that share an emotion vector, ordered by their first member.
/// All-zero (neutral) samples are never grouped: every model skips them.
std::vector<DuplicateGroup> find_duplicate_samples(const std::vector<TrainingSample>& samples);

/// What a group becomes, for the app and the CLI: "3 photos labelled happy=1 averaged
/// into one sample", "2 photos and 1 derived sample labelled sad=0.5 averaged into one sample".
std::string describe_averaging(const DuplicateGroup& group);

/// The samples with each duplicate group replaced by one sample, at its first member's
/// place: the mean displacement, source "mean of a, b, c", origin the members' origin
/// (their distinct origins joined by '+' when they differ). Other samples are unchanged
/// and keep their order. DataError when a group's displacement sizes differ.
std::vector<TrainingSample> average_duplicate_samples(const std::vector<TrainingSample>& samples);

}  // namespace mien
