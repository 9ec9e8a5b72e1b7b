#pragma once
// The window's chrome around the panels: menu bar, view tabs (toolbar), status bar and
// the modals (problems, autosave offer, unsaved changes). Everything it does to the app
// goes through App's commands and helpers.

namespace mien::gui {

class App;

/// One frame of the window's UI, between ImGui::NewFrame() and ImGui::Render(): keys,
/// the chrome, the current view's side panel and main area, the file dialog.
/// `now` is the frame's clock (seconds).
void draw_frame(App& app, double now);

/// Called first inside a menu: Escape closes it (ImGui 1.86 closes a menu only on a
/// click outside, and without keyboard navigation a menu that covers a small window
/// left no way out).
void close_menu_on_escape(const App& app);

}  // namespace mien::gui
