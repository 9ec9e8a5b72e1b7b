// inert_emotions: which sliders a model does nothing for (model_reach.h).

#include <vector>

#include "mien/model.h"
#include "mien/model_reach.h"
#include "mien/training_set.h"
#include "test_common.h"

namespace {

using mien::EmotionVector;
using mien::TrainingSample;

/// Happy-only samples: the mouth corners (points 18 and 22) rise by 0.1 * degree base.
std::vector<TrainingSample> happy_only() {
  std::vector<TrainingSample> samples;
  for (double degree : {0.6, 0.8, 1.0}) {
    TrainingSample s;
    s.emotion = {degree, 0, 0, 0, 0, 0};
    s.displacement.assign(60, 0.0);
    s.displacement[2 * 18 + 1] = 0.1 * degree;
    s.displacement[2 * 22 + 1] = 0.1 * degree;
    s.source = "happy " + std::to_string(degree);
    samples.push_back(s);
  }
  return samples;
}

}  // namespace

TEST_CASE("model reach: every bundled model moves the face for all six emotions") {
  for (const char* kind : {"rbn1", "rbn2", "additive"}) {
    INFO(kind);
    const auto model = mien::load_model(mien::test::assets() / "models" / (std::string(kind) + ".json"));
    CHECK(mien::inert_emotions(*model).empty());
  }
}

TEST_CASE("model reach: a model trained on smiles only moves nothing for the other five") {
  mien::TrainOptions options;
  options.kind = mien::model_kind::additive;
  const auto trained = mien::train_model(happy_only(), options, "happy only");
  CHECK(mien::inert_emotions(*trained.model) == std::vector<std::size_t>{1, 2, 3, 4, 5});
  // The bound is what decides: happy moves 0.1 base: inert under a bound of 0.2, not under 0.09.
  CHECK(mien::inert_emotions(*trained.model, 0.2).size() == 6);
  CHECK(mien::inert_emotions(*trained.model, 0.09).size() == 5);
}
