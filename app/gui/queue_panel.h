#pragma once
// The face queue and the background job on screen (queue_panel.cpp).

namespace mien::gui {

class App;

/// Height the strip takes over Annotate's photo (0 without a queue).
float queue_strip_height(const App& app);
/// A tile per face, coloured by state; a click opens that face.
void draw_queue_strip(App& app);
/// The counter, Previous / Next / Reviewed, how new faces start, Auto-place all, Export.
void draw_queue_side(App& app);
/// The Queue menu.
void draw_queue_menu(App& app);
/// The running job's progress and Cancel; false (nothing drawn) when no job runs.
bool draw_job_bar(App& app);

}  // namespace mien::gui
