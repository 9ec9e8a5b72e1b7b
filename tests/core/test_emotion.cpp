// The emotion sliders' one rule (emotion.h): the strict parser every front end uses and
// the one range, with the training labels' range derived from it.
#include <cmath>

#include <doctest/doctest.h>

#include "mien/emotion.h"
#include "mien/error.h"

using namespace mien;

TEST_CASE("emotion: one strict parser and one range for every front end") {
  CHECK(parse_emotion("") == EmotionVector{});
  CHECK(parse_emotion("sad=0.5,happy=1") == EmotionVector{1, 0.5, 0, 0, 0, 0});
  CHECK(parse_emotion("0,0,0,0,1,0.25") == EmotionVector{0, 0, 0, 0, 1, 0.25});
  CHECK_THROWS_WITH_AS(parse_emotion("joy=1"), doctest::Contains("unknown emotion 'joy'"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion("happy=abc"), doctest::Contains("expected a number"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion("happy=0x1"), doctest::Contains("expected a number"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion("happy=1,happy=0"), doctest::Contains("given twice"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion("happy=1,"), doctest::Contains("empty entry"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion("1,2,3"), doctest::Contains("six numbers"), UsageError);
  CHECK_THROWS_AS(parse_emotion("happy=1e10"), UsageError);
  CHECK_THROWS_AS(parse_emotion_value("nan", "happy"), UsageError);
  const EmotionVector wild{1e10, -1e10, 0.5, 0, 0, std::nan("")};
  const EmotionVector clamped = clamp_emotion(wild);
  CHECK(clamped[0] == kEmotionRange.max);
  CHECK(clamped[1] == kEmotionRange.min);
  CHECK(clamped[2] == 0.5);
  CHECK(clamped[5] == 0.0);
  CHECK(in_emotion_range(clamped));
  CHECK_FALSE(in_emotion_range(wild));
}

TEST_CASE("emotion: training labels take the slider range from the neutral face upwards") {
  CHECK(kLabelRange.min == 0.0);
  CHECK(kLabelRange.max == kEmotionRange.max);
  CHECK(in_range(EmotionVector{kEmotionRange.max, 0, 0, 0, 0, 0}, kLabelRange));
  CHECK_FALSE(in_range(EmotionVector{-0.25, 0, 0, 0, 0, 0}, kLabelRange));
  CHECK_FALSE(in_range(EmotionVector{0, 0, 0, 0, 0, std::nan("")}, kLabelRange));
  CHECK_FALSE(in_range(EmotionVector{0, 0, 0, 0, 0, std::nan("")}, kEmotionRange));
}
