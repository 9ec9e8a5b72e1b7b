#pragma once
// The face queue and the background job on screen (queue_panel.cpp).

#include <filesystem>
#include <map>

#include "gui/thumbnail_cache.h"

namespace mien::gui {

class App;

/// The strip's thumbnails: made off the UI thread, uploaded as GL textures when ready.
/// Made by the first strip drawn (inside the window's GL context; a headless App never
/// has one) and released with the App, in that context.
struct QueueThumbnails {
  ThumbnailCache cache;
  std::map<std::filesystem::path, unsigned> textures;  ///< GL texture names; 0 = unreadable photo
  std::map<std::filesystem::path, std::pair<int, int>> sizes;
  ~QueueThumbnails();
};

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
