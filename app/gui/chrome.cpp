#include "gui/chrome.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "gui/app.h"
#include "gui/presets.h"
#include "gui/queue_panel.h"
#include "gui/side_panel.h"
#include "gui/state_folder_banner.h"
#include "gui/status_bar.h"

namespace mien::gui {
namespace {

void menu_item(App& app, const std::string& name) {
  const Command* c = app.commands.find(name);
  if (!c) return;
  const std::string shortcut = c->shortcut_text();
  if (ImGui::MenuItem(c->label.c_str(), shortcut.empty() ? nullptr : shortcut.c_str(), false,
                      app.commands.is_enabled(name)))
    app.commands.run(name);
}

/// A View toggle: the menu shows a check mark while it is on.
void toggle_item(App& app, const std::string& name, bool on) {
  const Command* c = app.commands.find(name);
  if (!c) return;
  const std::string shortcut = c->shortcut_text();
  if (ImGui::MenuItem(c->label.c_str(), shortcut.empty() ? nullptr : shortcut.c_str(), on, app.commands.is_enabled(name)))
    app.commands.run(name);
}

/// Edit > Undo / Redo name the step they would take.
void undo_item(App& app, const std::string& name, bool possible, const std::string& step) {
  const Command* c = app.commands.find(name);
  if (!c) return;
  const std::string label = possible ? c->label + " " + step : c->label;
  if (ImGui::MenuItem(label.c_str(), c->shortcut_text().c_str(), false, possible)) app.commands.run(name);
}

/// BeginMenu that reports itself: the title's rectangle as "menu.<id>" while it is
/// closed and, while it is open, "menu.open" = id and the menu's window as "menu.<id>.window" (the GUI tests
/// click titles and check an open menu fits the window); Escape closes it.
bool begin_menu(App& app, const char* label, const char* id) {
  const bool open = ImGui::BeginMenu(label);
  // Once open, the last item is the menu's window's, not the title: the title is
  // reported while the menu is closed.
  if (!open) app.layout.item(std::string("menu.") + id);
  if (open) {
    close_menu_on_escape(app);
    app.layout.text("menu.open", id);
    app.layout.rect(std::string("menu.") + id + ".window", ImGui::GetWindowPos(), ImGui::GetWindowSize());
  }
  return open;
}

void draw_menu_bar(App& app) {
  if (!ImGui::BeginMenuBar()) return;
  AppState& state = app.state;
  auto item = [&app](const char* name) { menu_item(app, name); };
  if (begin_menu(app, "File", "file")) {
    item("file.open");
    if (ImGui::BeginMenu("Open recent", !state.recent.entries().empty())) {
      for (const std::string& r : state.recent.entries())
        if (ImGui::MenuItem(r.c_str())) {
          std::string path = r;  // open_path may reorder the list we iterate
          ImGui::EndMenu();
          ImGui::EndMenu();
          ImGui::EndMenuBar();
          app.open_path(path);
          return;
        }
      ImGui::Separator();
      item("file.clear-recent");
      ImGui::EndMenu();
    }
    item("file.save");
    item("file.save-as");
    ImGui::Separator();
    item("file.import-points");
    item("file.export-pts");
    item("file.export-tem");
    ImGui::Separator();
    item("train.new");
    item("train.open");
    item("train.open-default");
    item("train.save-as");
    ImGui::Separator();
    item("mix.export-frame");
    item("mix.export-animation");
    ImGui::Separator();
    item("file.quit");
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Edit", "edit")) {
    undo_item(app, "edit.undo", state.undo.can_undo(), state.undo.can_undo() ? state.undo.undo_label() : "");
    undo_item(app, "edit.redo", state.undo.can_redo(), state.undo.can_redo() ? state.undo.redo_label() : "");
    ImGui::Separator();
    item("edit.remove-last-point");
    item("edit.replace-selected");
    item("edit.clear-points");
    ImGui::Separator();
    item("edit.auto-place");
    ImGui::EndMenu();
  }
  draw_queue_menu(app);
  if (begin_menu(app, "View", "view")) {
    item("view.annotate");
    item("view.train");
    item("view.mix");
    item("view.teach");
    ImGui::Separator();
    item("view.fit");
    item("view.side-by-side");
    item("view.toggle-neutral");
    ImGui::Separator();
    toggle_item(app, "view.side-panel", !state.side.collapsed);
    toggle_item(app, "view.point-numbers", state.point_display.numbers);
    toggle_item(app, "view.contours", state.point_display.contours);
    toggle_item(app, "view.auto-zoom", state.point_display.auto_zoom);
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Model", "model")) {
    item("model.use-bundled");
    item("model.use-bundled-rbn1");
    item("model.use-bundled-rbn2");
    ImGui::Separator();
    item("model.load");
    item("model.save");
    item("train.run");
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Presets", "presets")) {
    item("mix.reset");
    for (const Preset& p : figure2_presets()) {
      if (p.id == "happy-1.0" || p.id == "happy+sad") ImGui::Separator();
      item(("mix.preset." + p.id).c_str());
    }
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Help", "help")) {
    // About: the bundled faces' credit (CC BY 4.0 asks for it wherever they are shown).
    ImGui::TextUnformatted("About mien: facial expression synthesis by RBF networks and image warping.");
    ImGui::TextUnformatted("Bundled faces: Face Research Lab London Set, L. DeBruine & B. Jones (2017), CC BY 4.0,");
    ImGui::TextUnformatted("  doi:10.6084/m9.figshare.5047666.v5 (assets/faces/ATTRIBUTION.md); astronaut: NASA, public domain.");
    ImGui::Separator();
    ImGui::TextUnformatted("Commands (for --exec and key bindings):");
    // The list scrolls inside at most half the window, so the menu never covers the
    // whole of a small window (at 640 x 400 it did, menu bar included).
    const float rows = static_cast<float>(app.commands.all().size());
    const float height = std::min(rows * ImGui::GetTextLineHeightWithSpacing(), 0.5f * ImGui::GetIO().DisplaySize.y);
    ImGui::BeginChild("##help-commands", ImVec2(ImGui::CalcTextSize("x").x * 96.0f, height));
    for (const auto& [name, c] : app.commands.all())
      ImGui::Text("%-28s %-22s %s", name.c_str(), c.shortcut_text().c_str(), c.label.c_str());
    ImGui::EndChild();
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

/// The four views as tabs, each labelled with its command's shortcut.
void draw_toolbar(App& app) {
  // The side panel's collapse arrow (View > Side panel, Ctrl+B).
  if (ImGui::ArrowButton("##side-panel", app.state.side.collapsed ? ImGuiDir_Right : ImGuiDir_Left))
    app.commands.run("view.side-panel");
  app.layout.item("toolbar.side-panel");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", app.commands.label_with_shortcut(app.state.side.collapsed ? "Show the side panel" : "Hide the side panel",
                                                             "view.side-panel").c_str());
  ImGui::SameLine();
  for (View v : {View::annotate, View::train, View::mix, View::teach}) {
    const std::string name = std::string("view.") + view_name(v);
    const Command* c = app.commands.find(name);
    const std::string label = app.commands.label_with_shortcut(c ? c->label : name, name);
    const bool active = app.state.view == v;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(label.c_str())) app.commands.run(name);
    app.layout.item(std::string("tab.") + view_name(v));
    if (active) ImGui::PopStyleColor();
    ImGui::SameLine();
  }
  ImGui::TextDisabled("|  %s", app.title().c_str());
  draw_state_folder_banner(app.state, app.layout);
}

// ImGui 1.86 indexes keys by the backend's (GLFW's) key codes.
bool dismissed() { return ImGui::IsKeyPressed(GLFW_KEY_ENTER) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE); }

void draw_modals(App& app) {
  AppState& state = app.state;
  if (!state.messages.pending_error.empty() && !ImGui::IsPopupOpen("Problem")) ImGui::OpenPopup("Problem");
  if (ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(560.0f);
    ImGui::TextUnformatted(state.messages.pending_error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", ImVec2(120, 0)) || dismissed()) {
      state.messages.pending_error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (!state.autosave_offer.empty() && !ImGui::IsPopupOpen("Restore autosave?")) ImGui::OpenPopup("Restore autosave?");
  if (ImGui::BeginPopupModal("Restore autosave?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Unsaved edits of this face were found (kept as they were made):\n%s", state.autosave_offer.c_str());
    const bool restore = ImGui::Button("Restore");
    app.layout.item("modal.restore");  // where the GUI tests click
    if (restore) {
      app.restore_autosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it")) {
      app.discard_autosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Not now")) {
      state.autosave_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (app.auto_place_prompt) {
    ImGui::OpenPopup("Replace the placed points?");
    app.auto_place_prompt = false;
  }
  if (ImGui::BeginPopupModal("Replace the placed points?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Auto-place (dlib) puts all %d points anew on %s,\nreplacing the %zu placed now. Ctrl+Z brings them back.",
                static_cast<int>(state.schema->size()), state.face.image_path.filename().string().c_str(),
                state.edit.points.size());
    // The keys from the window's own events (see close_menu_on_escape): a fast Enter is not lost.
    const auto pressed = [&app](int key) {
      return std::any_of(app.key_events().begin(), app.key_events().end(), [key](const App::KeyEvent& k) { return k.key == key; });
    };
    const bool replace = ImGui::Button("Replace (Enter)") || pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER);
    app.layout.item("modal.auto-place-replace");
    if (replace) {
      ImGui::CloseCurrentPopup();
      app.commands.run("edit.auto-place", "replace");
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep mine (Esc)") || pressed(GLFW_KEY_ESCAPE)) {
      state.messages.info("auto-place cancelled: the placed points are kept");
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (app.unsaved_prompt) {
    ImGui::OpenPopup("Unsaved changes");
    app.unsaved_prompt = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Quit with these unsaved?");
    if (state.face_dirty()) ImGui::BulletText("annotation of %s", state.face.image_path.filename().string().c_str());
    if (state.training_dirty()) ImGui::BulletText("the training set");
    if (state.model.unsaved)
      ImGui::BulletText("the trained model (%s), not saved to a file", state.model.model->kind().c_str());
    app.layout.text("unsaved", std::string(state.face_dirty() ? "annotation " : "") +
                                   (state.training_dirty() ? "training-set " : "") + (state.model.unsaved ? "model" : ""));
    const int files_to_choose = (state.face_dirty() && (is_bundled(state.face.annotation_path) || state.face.annotation_path.empty())) +
                                (state.training_dirty() && (state.training_doc.path.empty() || is_bundled(state.training_doc.path))) +
                                (state.model.unsaved ? 1 : 0);
    if (files_to_choose > 0)
      ImGui::TextDisabled("Save all asks where to save %d of them, one after another, then quits.", files_to_choose);
    const bool save = ImGui::Button("Save all");
    app.layout.item("modal.save-quit");
    if (save) {
      ImGui::CloseCurrentPopup();
      app.save_all_and_quit();
    }
    ImGui::SameLine();
    const bool discard = ImGui::Button("Discard all");
    app.layout.item("modal.quit-discard");
    if (discard) {
      app.commands.run("file.quit-discard");
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

/// What the GUI tests read back (--print-layout): the view, title, status and sliders.
void report_layout(App& app) {
  const AppState& state = app.state;
  app.layout.text("view", view_name(state.view));
  app.layout.text("title", app.title());
  app.layout.text("status", state.messages.status);
  app.layout.text("model", state.model.model ? state.model.label : "");
  app.layout.text("undo", state.undo.can_undo() ? state.undo.undo_label() : "");
  app.layout.value("view.numbers", state.point_display.numbers ? 1 : 0);
  app.layout.value("view.contours", state.point_display.contours ? 1 : 0);
  app.layout.value("placed", static_cast<double>(state.edit.points.size()));
  app.layout.value("frame", app.frame_index());
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    app.layout.value("mix." + std::string(kEmotionNames[i]), state.edit.mix[i]);
  const ImGuiIO& io = ImGui::GetIO();
  app.layout.end_frame(static_cast<int>(io.DisplaySize.x), static_cast<int>(io.DisplaySize.y));
}

}  // namespace

void close_menu_on_escape(const App& app) {
  // The window's own key events, not ImGui::IsKeyPressed: ImGui 1.86 samples keys once a
  // frame and misses a press and release that both fall between two frames.
  const auto& keys = app.key_events();
  if (std::any_of(keys.begin(), keys.end(), [](const App::KeyEvent& k) { return k.key == GLFW_KEY_ESCAPE; }))
    ImGui::CloseCurrentPopup();
}

void draw_frame(App& app, double now) {
  app.begin_frame(now);
  const ImGuiIO& io = ImGui::GetIO();
  app.dispatch_keys(app.dialog.is_open() || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId), io.WantTextInput);

  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::Begin("mien", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PopStyleVar();
  draw_menu_bar(app);
  draw_toolbar(app);

  const float status_h = ImGui::GetFrameHeightWithSpacing();
  // The side panel takes at most a share of the window (side_panel.h): the photo stays
  // visible in a small window. Collapsed, only the splitter is left to bring it back.
  const float side_w = app.state.side.effective_width(io.DisplaySize.x);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (side_w > 0.0f) {
    ImGui::BeginChild("side", ImVec2(side_w, avail.y - status_h), true);
    // Tab is the app's neutral/synthesized toggle (view.toggle-neutral): ImGui's tabbing
    // would also turn the panel's first slider into a text field, and the next Tab would go
    // there instead of to the view. Ctrl+click still types a value into a slider.
    ImGui::PushAllowKeyboardFocus(false);
    switch (app.state.view) {
      case View::annotate: app.annotate_panel.draw_side(app); break;
      case View::train: app.train_panel.draw_side(app); break;
      case View::mix: app.mix_panel.draw_side(app); break;
      case View::teach: app.teach_panel.draw_side(app); break;
    }
    ImGui::PopAllowKeyboardFocus();
    ImGui::EndChild();
    app.layout.item("side");
    ImGui::SameLine(0.0f, 0.0f);
  }
  draw_side_splitter(app, avail.y - status_h);
  ImGui::SameLine(0.0f, 0.0f);
  ImGui::BeginChild("main", ImVec2(0, avail.y - status_h), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const ImVec2 main_size = ImGui::GetContentRegionAvail();
  switch (app.state.view) {
    case View::annotate: app.annotate_panel.draw_main(app, main_size); break;
    case View::train: app.train_panel.draw_main(app, main_size); break;
    case View::mix: app.mix_panel.draw_main(app, main_size); break;
    case View::teach: app.teach_panel.draw_main(app, main_size); break;
  }
  ImGui::EndChild();
  draw_status_bar(app);
  draw_modals(app);
  app.dialog.draw(&app.layout);
  ImGui::End();

  report_layout(app);
  app.end_frame();
}

void undo_guard(App& app, const std::string& label, const std::function<void(Editable&)>& revert) {
  app.edit_session(label, ImGui::IsItemActivated(), ImGui::IsItemDeactivatedAfterEdit(), ImGui::IsItemDeactivated(),
                   revert);
}

}  // namespace mien::gui
