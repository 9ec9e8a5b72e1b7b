// The Mix view's caption over the photo it warps (neutral_caption.h): neutral only when
// known or named so, a warning when the file name names an expression.
#include <doctest/doctest.h>

#include "gui/neutral_caption.h"

using mien::gui::neutral_caption;

TEST_CASE("neutral caption: known or named neutral, named expressions warned, anything else 'taken as neutral'") {
  CHECK(neutral_caption("/faces/anna.jpg", true).text == "neutral");
  CHECK_FALSE(neutral_caption("/faces/anna.jpg", true).warning);
  CHECK(neutral_caption("/london/013_neutral.jpg", false).text == "neutral");
  // London's smiles, and the usual words for the six emotions, in any case and with numbers.
  for (const char* name : {"013_smile.jpg", "Bob-Happy2.png", "x_SURPRISED.jpeg", "anger_01.jpg", "disgust.png",
                           "s3 sad.jpg", "fearful.jpg", "laughing.jpg"}) {
    CAPTURE(name);
    CHECK(neutral_caption(name, false).warning);
    CHECK(neutral_caption(name, false).text.find("warped as if neutral") != std::string::npos);
  }
  CHECK(neutral_caption("013_smile.jpg", false).text.rfind("'smile' photo", 0) == 0);
  // A name saying nothing: no warning, but no claim that it is a neutral either.
  CHECK(neutral_caption("IMG_2041.jpg", false).text == "photo, taken as neutral");
  CHECK_FALSE(neutral_caption("IMG_2041.jpg", false).warning);
}
