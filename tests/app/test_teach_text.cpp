// Teach's paragraphs describe the model loaded, read from its centres (teach_text.cpp):
// a walk-through's RBN1 trained on happy alone was described as "every emotion at
// degrees 1.0 to 0.6", the bundled model's words.
#include <doctest/doctest.h>

#include "gui/teach_view.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/training_set.h"

using namespace mien;

namespace {
std::string step3_text(const ExpressionModel& model) {
  gui::TeachInputs in;
  in.model = &model;
  return gui::TeachView::paragraph(3, in);
}
}  // namespace

TEST_CASE("Teach text: the bundled RBN1 and RBN2 are described by what their centres cover") {
  const auto rbn1 = load_model(asset_path("models/rbn1.json"));
  const std::string one = step3_text(*rbn1);
  CAPTURE(one);
  CHECK(one.find("RBN1, the paper's network for degrees, trained on every emotion at degrees 1 to 0.6") != std::string::npos);
  CHECK(one.find("not trained on") == std::string::npos);
  const auto rbn2 = load_model(asset_path("models/rbn2.json"));
  const std::string two = step3_text(*rbn2);
  CAPTURE(two);
  CHECK(two.find("RBN2, the paper's network for mixtures, trained on every emotion at 1 (") != std::string::npos);
}

TEST_CASE("Teach text: an RBN1 trained on happy alone says so, and names the sliders that move nothing") {
  std::vector<TrainingSample> happy;
  for (double d : {1.0, 0.8, 0.6}) {
    EmotionVector e{};
    e[0] = d;
    happy.push_back({e, std::vector<double>(60, 0.1 * d), "happy " + std::to_string(d)});
  }
  TrainOptions options;
  options.kind = "rbn1";
  options.sigma = 0.5;
  const auto trained = train_model(happy, options, "test");
  const std::string text = step3_text(*trained.model);
  CAPTURE(text);
  CHECK(text.find("trained on happy at degrees 1 to 0.6; not trained on sad, angry, fear, surprised, disgusted") !=
        std::string::npos);
  CHECK(text.find("every emotion") == std::string::npos);
}
