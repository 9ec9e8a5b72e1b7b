// Samples that share an emotion vector, found and averaged (duplicate_samples.h).
#include "mien/duplicate_samples.h"

#include <algorithm>

#include "mien/error.h"

namespace mien {
namespace {

bool is_neutral(const EmotionVector& e) {
  return std::all_of(e.begin(), e.end(), [](double v) { return v == 0.0; });
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::vector<DuplicateGroup> find_duplicate_samples(const std::vector<TrainingSample>& samples) {
  std::vector<DuplicateGroup> groups;  // every distinct input first; the singletons dropped below
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrainingSample& s = samples[i];
    if (is_neutral(s.emotion)) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const DuplicateGroup& g) { return g.emotion == s.emotion; });
    if (it == groups.end()) it = groups.insert(groups.end(), DuplicateGroup{s.emotion, {}, 0});
    it->members.push_back(i);
    if (s.origin == "annotated") ++it->photos;
  }
  groups.erase(std::remove_if(groups.begin(), groups.end(), [](const DuplicateGroup& g) { return g.members.size() < 2; }),
               groups.end());
  return groups;
}

std::string describe_averaging(const DuplicateGroup& g) {
  const std::size_t derived = g.members.size() - g.photos;
  std::string who;
  if (g.photos > 0) who = plural(g.photos, "photo", "photos");
  if (derived > 0) who += (who.empty() ? "" : " and ") + plural(derived, "derived sample", "derived samples");
  return who + " labelled " + format_emotion(g.emotion) + " averaged into one sample";
}

std::vector<TrainingSample> average_duplicate_samples(const std::vector<TrainingSample>& samples) {
  const std::vector<DuplicateGroup> groups = find_duplicate_samples(samples);
  std::vector<bool> absorbed(samples.size(), false);  // members after a group's first
  std::vector<TrainingSample> merged_at(samples.size());
  std::vector<bool> is_first(samples.size(), false);
  for (const DuplicateGroup& g : groups) {
    const TrainingSample& first = samples[g.members.front()];
    TrainingSample mean;
    mean.emotion = g.emotion;
    mean.displacement.assign(first.displacement.size(), 0.0);
    std::vector<std::string> origins;
    std::string sources;
    for (std::size_t index : g.members) {
      const TrainingSample& s = samples[index];
      if (s.displacement.size() != mean.displacement.size())
        throw DataError("averaging samples at " + format_emotion(g.emotion) + ": " + s.source + " has " +
                        std::to_string(s.displacement.size()) + " displacement values, " + first.source + " " +
                        std::to_string(first.displacement.size()));
      for (std::size_t k = 0; k < mean.displacement.size(); ++k) mean.displacement[k] += s.displacement[k];
      if (std::find(origins.begin(), origins.end(), s.origin) == origins.end()) origins.push_back(s.origin);
      sources += (sources.empty() ? "" : ", ") + s.source;
      if (index != g.members.front()) absorbed[index] = true;
    }
    for (double& v : mean.displacement) v /= static_cast<double>(g.members.size());
    std::sort(origins.begin(), origins.end());
    mean.origin.clear();  // TrainingSample starts as "annotated"
    for (const std::string& o : origins) mean.origin += (mean.origin.empty() ? "" : "+") + o;
    mean.source = "mean of " + sources;
    merged_at[g.members.front()] = std::move(mean);
    is_first[g.members.front()] = true;
  }
  std::vector<TrainingSample> out;
  out.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (absorbed[i]) continue;
    out.push_back(is_first[i] ? std::move(merged_at[i]) : samples[i]);
  }
  return out;
}

}  // namespace mien
