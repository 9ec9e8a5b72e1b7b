#pragma once
// The status bar: the last message on the left, the statistics on the right. The
// statistics say what is current (the open face's placed points in Annotate; the
// frame cost, and while the warp was redrawn in the last two seconds its averages), and
// the message is cut to the room left of them ("..."), never drawn over them.

#include <string>

namespace mien::gui {

class App;

/// The right-hand text for the app's current state (no ImGui: also for tests).
std::string status_statistics(const App& app);

void draw_status_bar(App& app);

}  // namespace mien::gui
