// The animation frame maths (animation.h), shared by `mien animate` and the app's export.
#include <doctest/doctest.h>

#include "mien/animation.h"
#include "mien/emotion.h"
#include "mien/error.h"

using namespace mien;

TEST_CASE("animation: easing curves start at 0, end at 1 and are monotone") {
  for (Easing e : {Easing::linear, Easing::ease_in_out, Easing::ease_in, Easing::ease_out}) {
    CAPTURE(easing_name(e));
    CHECK(ease(e, 0.0) == 0.0);
    CHECK(ease(e, 1.0) == 1.0);
    CHECK(ease(e, -0.5) == 0.0);  // clamped
    CHECK(ease(e, 1.5) == 1.0);
    double last = 0.0;
    for (int i = 1; i <= 100; ++i) {
      const double v = ease(e, i / 100.0);
      CHECK(v >= last);
      last = v;
    }
    CHECK(parse_easing(easing_name(e)) == e);
  }
  CHECK(ease(Easing::ease_in_out, 0.5) == 0.5);   // symmetric
  CHECK(ease(Easing::ease_in_out, 0.25) == doctest::Approx(0.15625));  // 3/16 - 2/64
  CHECK(ease(Easing::ease_in, 0.5) == 0.25);
  CHECK(ease(Easing::ease_out, 0.5) == 0.75);
  CHECK_THROWS_WITH_AS(parse_easing("bounce"), doctest::Contains("ease-in-out"), UsageError);
}

TEST_CASE("animation: linear frames from neutral are the mixture scaled by k/(F-1), as the app exported") {
  const EmotionVector mix = parse_emotion("happy=0.8,surprised=0.4");
  const auto frames = animation_frames({EmotionVector{}, mix}, 25);
  REQUIRE(frames.size() == 25);
  for (int k = 0; k < 25; ++k) {
    const double t = static_cast<double>(k) / 24;
    for (std::size_t i = 0; i < kEmotionCount; ++i) CHECK(frames[static_cast<std::size_t>(k)][i] == mix[i] * t);
  }
  CHECK(frames.front() == EmotionVector{});
  CHECK(frames.back() == mix);
}

TEST_CASE("animation: a path through several keyframes passes through each one exactly") {
  const EmotionVector a = parse_emotion("happy=1"), b = parse_emotion("sad=1"), c = parse_emotion("surprised=0.5");
  // 3 keyframes, 2 segments; 9 frames put frame 4 exactly on the middle keyframe.
  for (Easing e : {Easing::linear, Easing::ease_in_out}) {
    const auto frames = animation_frames({a, b, c}, 9, e);
    REQUIRE(frames.size() == 9);
    CHECK(frames[0] == a);
    CHECK(frames[4] == b);
    CHECK(frames[8] == c);
  }
  // Linear: frame 2 is halfway between a and b.
  const auto lin = animation_frames({a, b, c}, 9, Easing::linear);
  CHECK(lin[2][0] == doctest::Approx(0.5));
  CHECK(lin[2][1] == doctest::Approx(0.5));
  // Ease-in-out at a quarter of the first segment: 0.15625 of the way.
  const auto eased = animation_frames({a, b}, 5, Easing::ease_in_out);
  CHECK(eased[1][0] == doctest::Approx(1.0 - 0.15625));
  CHECK(eased[1][1] == doctest::Approx(0.15625));
}

TEST_CASE("animation: bad requests are refused") {
  CHECK_THROWS_AS(animation_frames({EmotionVector{}}, 1), DataError);
  CHECK_THROWS_AS(animation_frames({}, 10), DataError);
  // One keyframe: a still of that many frames.
  const auto still = animation_frames({parse_emotion("fear=0.3")}, 3);
  REQUIRE(still.size() == 3);
  CHECK(still[2] == parse_emotion("fear=0.3"));
}
