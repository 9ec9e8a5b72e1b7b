#include "gui/sample_summary.h"

#include <algorithm>

#include <Eigen/Core>

#include "mien/rbf.h"

namespace mien::gui {
namespace {

std::optional<std::pair<double, double>> distance_range(const std::vector<TrainingSample>& samples) {
  std::vector<EmotionVector> distinct;
  for (const auto& s : samples)
    if (std::find(distinct.begin(), distinct.end(), s.emotion) == distinct.end()) distinct.push_back(s.emotion);
  if (distinct.size() < 2) return std::nullopt;
  Eigen::MatrixXd inputs(static_cast<Eigen::Index>(distinct.size()), static_cast<Eigen::Index>(kEmotionCount));
  for (std::size_t i = 0; i < distinct.size(); ++i)
    for (std::size_t k = 0; k < kEmotionCount; ++k)
      inputs(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = distinct[i][k];
  return input_distance_range(inputs);
}

}  // namespace

const SampleSummary& SampleSummaryCache::get(const std::vector<TrainingSample>& samples) {
  std::vector<Key> key;
  key.reserve(samples.size());
  for (const TrainingSample& s : samples) key.push_back({s.emotion, s.origin == "annotated"});
  if (valid_ && key == key_) return summary_;
  summary_.distance_range = distance_range(samples);
  summary_.duplicates = find_duplicate_samples(samples);
  key_ = std::move(key);
  valid_ = true;
  ++computations_;
  return summary_;
}

}  // namespace mien::gui
