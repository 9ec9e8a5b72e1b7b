// Teach in the app: the step list, the shared sliders and the step's own controls at
// the side; the page (teach_view.h) in the main area; the step commands and keys
// (PgDn / PgUp, what presentation clickers send); PNG export of the page.
#include <algorithm>

#include <imgui.h>

#include "gui/app.h"
#include "gui/teach_offscreen.h"
#include "gui/teach_view.h"
#include "mien/paths.h"

namespace mien::gui {
namespace {

TeachInputs inputs(const App& app) {
  const AppState& s = app.state;
  TeachInputs in;
  in.photo = &s.mix_face().image;  // the subject's neutral, as Mix (app_state.h mix_face)
  in.photo_revision = s.mix_face().image_revision;
  if (!s.mix_face().display.empty()) {  // a very large photo: its display copy is drawn, as in Mix
    in.texture = &s.mix_face().display;
    in.texture_factor = s.mix_face().display_factor;
  }
  in.neutral = &s.mix_points();
  in.model = s.model.model.get();
  in.model_label = s.model.label;
  in.emotion = MixPanel::shown_emotion(app);
  in.schema = s.schema;
  in.time = app.now;
  return in;
}

}  // namespace

TeachPanel::TeachPanel() : view(std::make_unique<TeachView>()) { view->upload_in_steps = true; }
TeachPanel::~TeachPanel() = default;

void TeachPanel::register_commands(App& app) {
  auto in_teach = [&app] { return app.state.view == View::teach; };
  auto go = [this, &app](int step) {
    view->settings.step = std::clamp(step, 1, kTeachSteps);
    if (view->settings.step == 2) view->settings.animation_start = app.now;  // replay the normalization
  };
  // PgDn / PgUp: what presentation clickers send.
  app.commands.add({"teach.next", "Next step", {Shortcut{GLFW_KEY_PAGE_DOWN}},
                    [this, go](const std::string&) { go(view->settings.step + 1); }, in_teach});
  app.commands.add({"teach.previous", "Previous step", {Shortcut{GLFW_KEY_PAGE_UP}},
                    [this, go](const std::string&) { go(view->settings.step - 1); }, in_teach});
  app.commands.add({"teach.step", "Go to step N (1-6)", {}, [go, &app](const std::string& arg) {
    const int n = std::atoi(arg.c_str());
    if (n < 1 || n > kTeachSteps) return app.state.messages.error("teach.step: expected 1 to 6, got '" + arg + "'");
    go(n);
  }, {}});
  app.commands.add({"teach.presenter", "Presenter mode (large text)", {}, [this](const std::string&) {
    view->settings.presenter = !view->settings.presenter;
  }, {}});
  app.commands.add({"teach.export", "Export this step as PNG...", {}, [this, &app](const std::string& arg) {
    const std::string stem = "teach_step" + std::to_string(view->settings.step);
    if (!arg.empty()) return export_png(app, arg);
    app.dialog.open("Export step", FileDialog::Mode::save, {".png"}, app.dialog_dir(),
                    [this, &app](const std::filesystem::path& p) { export_png(app, p.string()); }, stem + ".png");
  }, [&app] { return app.state.mix_complete(); }});
}

bool TeachPanel::busy(double now) const { return view->animating(now) || view->uploading(); }

void TeachPanel::export_png(App& app, const std::string& path) {
  try {
    TeachInputs in = inputs(app);
    in.time = -1.0;  // animations at their end state: a slide shows the result
    const Image page = render_teach_page(in, view->settings, 1280, 800);
    save_png(path, convert_channels(page, 3));
    app.state.messages.info("exported step " + std::to_string(view->settings.step) + " to " + path);
  } catch (const std::exception& e) {
    app.state.messages.error("export step: " + std::string(e.what()));
  }
}

void TeachPanel::draw_side(App& app) {
  AppState& s = app.state;
  TeachSettings& t = view->settings;
  ImGui::TextUnformatted("Teach: the method in six steps");
  ImGui::Separator();
  for (int k = 1; k <= kTeachSteps; ++k) {
    const std::string label = std::to_string(k) + "  " + teach_step_title(k);
    if (ImGui::Selectable(label.c_str(), t.step == k)) app.commands.run("teach.step", std::to_string(k));
    app.layout.item("teach.step." + std::to_string(k));
  }
  if (ImGui::Button(app.commands.label_with_shortcut("< Previous", "teach.previous").c_str())) app.commands.run("teach.previous");
  app.layout.item("teach.previous");
  ImGui::SameLine();
  if (ImGui::Button((app.commands.label_with_shortcut("Next", "teach.next") + " >").c_str())) app.commands.run("teach.next");
  app.layout.item("teach.next");
  bool presenter = t.presenter;
  if (ImGui::Checkbox("Presenter mode (large text)", &presenter)) app.commands.run("teach.presenter");
  if (ImGui::Button("Export this step as PNG...")) app.commands.run("teach.export");
  ImGui::Separator();
  ImGui::TextUnformatted("Sliders (shared with Mix):");
  draw_emotion_sliders(app, "teach.slider.");
  if (ImGui::Button("Neutral")) app.commands.run("mix.reset");
  ImGui::Separator();
  view->draw_controls(inputs(app));
  if (!s.model.model) ImGui::TextWrapped("No model: load one (File > Load model) or train one.");
}

void TeachPanel::draw_main(App& app, ImVec2 size) {
  const TeachInputs in = inputs(app);
  view->draw_page(in, size, &app.layout);
  app.layout.value("teach.presenter", view->settings.presenter ? 1 : 0);
}

}  // namespace mien::gui
