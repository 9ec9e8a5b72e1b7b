// ClickCounter (app/gui/click_counter.h): double clicks from the presses' own times, so
// slow frames neither merge nor split them.
#include <doctest/doctest.h>

#include "gui/click_counter.h"

using mien::gui::ClickCounter;

TEST_CASE("ClickCounter: two presses polled in one slow frame are a double click, far apart in time or place, not") {
  ClickCounter c;
  c.press(10.000, 100, 100);
  CHECK_FALSE(c.take_double_click());  // one press
  c.press(10.001, 101, 100);           // the second press of the pair, polled with the first's frame
  CHECK(c.take_double_click());
  CHECK_FALSE(c.take_double_click());  // taken: cleared

  // Two frames of 200 ms between the presses as polled: 0.40 s, over ImGui's 0.30 s, a double click here.
  c.press(20.0, 50, 50);
  c.press(20.0 + 0.40, 50, 54);
  CHECK(c.take_double_click());

  // A third press after a double click starts a new pair: not a second double click.
  c.press(20.0 + 0.45, 50, 54);
  CHECK_FALSE(c.take_double_click());

  // Too late (more than kMaxSeconds) or too far (more than kMaxDistance pixels): two single clicks.
  c.press(30.0, 10, 10);
  c.press(30.0 + ClickCounter::kMaxSeconds + 0.01, 10, 10);
  CHECK_FALSE(c.take_double_click());
  c.press(40.0, 10, 10);
  c.press(40.1, 10 + ClickCounter::kMaxDistance + 1, 10);
  CHECK_FALSE(c.take_double_click());
  // ... and the far press pairs with the next one near it.
  c.press(40.2, 10 + ClickCounter::kMaxDistance + 2, 10);
  CHECK(c.take_double_click());
}
