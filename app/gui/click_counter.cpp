#include "gui/click_counter.h"

#include <cmath>

namespace mien::gui {

void ClickCounter::press(double seconds, double x, double y) {
  if (have_last_ && seconds - last_seconds_ <= kMaxSeconds && std::hypot(x - last_x_, y - last_y_) <= kMaxDistance) {
    double_click_ = true;
    have_last_ = false;  // a third press starts a new pair, as in ImGui
    return;
  }
  have_last_ = true;
  last_seconds_ = seconds;
  last_x_ = x;
  last_y_ = y;
}

bool ClickCounter::take_double_click() {
  const bool d = double_click_;
  double_click_ = false;
  return d;
}

}  // namespace mien::gui
