// The Train panel's sample summary (gui/sample_summary.h): the paper's sigma range and
// the shared-label groups, computed once per set of labels rather than every frame.
#include <cmath>

#include "gui/sample_summary.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;

namespace {

TrainingSample sample(EmotionVector emotion, double dx, const char* origin = "annotated") {
  TrainingSample s;
  s.emotion = emotion;
  s.displacement = {dx, 0.0};
  s.origin = origin;
  return s;
}

}  // namespace

TEST_CASE("sample summary: the sigma range and shared labels, recomputed only when a label changes") {
  EmotionVector happy{}, sad{}, happy_half{};
  happy[0] = 1.0;
  sad[1] = 1.0;
  happy_half[0] = 0.5;
  std::vector<TrainingSample> samples{sample(happy, 0.1), sample(sad, 0.2), sample(happy, 0.3),
                                      sample(happy_half, 0.4, "measured")};
  SampleSummaryCache cache;
  const SampleSummary& first = cache.get(samples);
  // Distinct inputs happy, sad, happy/2: nearest pair happy-happy/2 (0.5), farthest happy-sad (sqrt 2).
  REQUIRE(first.distance_range);
  CHECK(first.distance_range->first == doctest::Approx(0.5));
  CHECK(first.distance_range->second == doctest::Approx(std::sqrt(2.0)));
  REQUIRE(first.duplicates.size() == 1);
  CHECK(first.duplicates[0].members == std::vector<std::size_t>{0, 2});
  CHECK(first.duplicates[0].photos == 2);
  CHECK(cache.computations() == 1);

  // Another frame, the same samples; then only a displacement moved: nothing recomputed.
  (void)cache.get(samples);
  samples[1].displacement[0] = 0.9;
  (void)cache.get(samples);
  CHECK(cache.computations() == 1);

  // A label changes: recomputed, and the groups follow.
  samples[2].emotion = sad;
  const SampleSummary& relabelled = cache.get(samples);
  CHECK(cache.computations() == 2);
  REQUIRE(relabelled.duplicates.size() == 1);
  CHECK(relabelled.duplicates[0].members == std::vector<std::size_t>{1, 2});

  // An origin changes (a photo becomes a derived sample): the photo count follows.
  samples[2].origin = "authored";
  CHECK(cache.get(samples).duplicates[0].photos == 1);
  CHECK(cache.computations() == 3);

  // One distinct input: no range.
  const std::vector<TrainingSample> one{sample(happy, 0.1), sample(happy, 0.2)};
  CHECK_FALSE(cache.get(one).distance_range);
}
