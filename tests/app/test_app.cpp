// The app's commands driven headless: an App constructed without a window or a GL
// context, its commands run by name as --exec scripts, menus and keys run them. Nothing
// here renders (export needs the window's GL context; the GUI tests cover it).
#include <cstdlib>
#include <fstream>

#include "gui/app.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/paths.h"
#include "isolated_config.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;
using mien::test::IsolatedConfig;

namespace {

AppOptions options(std::vector<std::string> files = {}) {
  AppOptions o;
  o.files = std::move(files);
  o.autosave_prompt = false;
  return o;
}

/// A copy of the bundled photo in a fresh folder, without an annotation.
fs::path copied_photo(const std::string& test) {
  const fs::path dir = mien::test::temp_dir(test);
  fs::copy_file(asset_path(kDefaultFace), dir / "face.png");
  return dir / "face.png";
}

Shape bundled_points() { return read_annotation(asset_path(kDefaultFacePoints)).points; }

}  // namespace

TEST_CASE("App: constructed without a window or GL, it opens the bundled face and model") {
  IsolatedConfig config;
  App app(options());
  CHECK_FALSE(app.has_renderers());
  CHECK(app.state.face.has_image());
  CHECK(app.state.edit.points == bundled_points());
  REQUIRE(app.state.model.model != nullptr);
  CHECK(app.state.model.label == fs::path(kDefaultModel).filename().string() + " (bundled)");
  CHECK(app.state.view == View::mix);
  CHECK_FALSE(app.state.dirty());
  CHECK_FALSE(app.state.undo.can_undo());  // opening files is not an edit
  CHECK(app.state.messages.pending_error.empty());
}

TEST_CASE("App: mix.set takes the CLI's --emotion text, and bad values are errors shown to the user") {
  IsolatedConfig config;
  App app(options());
  REQUIRE(app.commands.run("mix.set", "happy=0.8,sad=0.25"));
  CHECK(app.state.edit.mix == EmotionVector{0.8, 0.25, 0, 0, 0, 0});
  CHECK(app.state.undo.undo_label() == "set sliders");

  // Each bad value: an error naming the problem, the sliders unchanged, no undo step.
  const std::pair<const char*, const char*> bad[] = {
      {"happy=abc", "expected a number, got 'abc'"},
      {"happy=", "expected a number, got ''"},
      {"happy=0x1", "expected a number, got '0x1'"},
      {"happy=nan", "expected a number, got 'nan'"},
      {"grumpy=1", "unknown emotion 'grumpy'"},
      {"happy=1,happy=0.5", "happy is given twice"},
      {"happy", "expected name=value pairs"},
  };
  for (const auto& [text, message] : bad) {
    CAPTURE(text);
    app.state.messages.pending_error.clear();
    const std::size_t steps = app.state.undo.size();
    app.commands.run("mix.set", text);
    CHECK(app.state.messages.pending_error.find("mix.set: ") == 0);
    CHECK(app.state.messages.pending_error.find(message) != std::string::npos);
    CHECK(app.state.edit.mix == EmotionVector{0.8, 0.25, 0, 0, 0, 0});
    CHECK(app.state.undo.size() == steps);
  }

  // The range is emotion.h's, whatever its numbers: its ends are accepted, past them refused.
  char at_max[64], past_max[64], at_min[64];
  std::snprintf(at_max, sizeof at_max, "surprised=%g", kEmotionRange.max);
  std::snprintf(past_max, sizeof past_max, "surprised=%g", kEmotionRange.max + 0.5);
  std::snprintf(at_min, sizeof at_min, "fear=%g", kEmotionRange.min);
  app.state.messages.pending_error.clear();
  app.commands.run("mix.set", at_max);
  CHECK(app.state.edit.mix[4] == kEmotionRange.max);
  app.commands.run("mix.set", at_min);
  CHECK(app.state.edit.mix[3] == kEmotionRange.min);
  CHECK(app.state.messages.pending_error.empty());
  app.commands.run("mix.set", past_max);
  CHECK(app.state.messages.pending_error.find("is outside") != std::string::npos);
  CHECK(app.state.edit.mix[3] == kEmotionRange.min);
}

TEST_CASE("App: undo and redo of point edits and slider presets, with their labels") {
  IsolatedConfig config;
  App app(options());
  const Shape all = app.state.edit.points;
  REQUIRE(app.commands.run("edit.remove-last-point"));
  CHECK(app.state.edit.points.size() == all.size() - 1);
  REQUIRE(app.commands.run("mix.preset.happy"));
  const EmotionVector happy = app.state.edit.mix;
  CHECK(happy[0] > 0);
  CHECK(app.state.face_dirty());

  REQUIRE(app.commands.run("edit.undo"));
  CHECK(app.state.edit.mix == EmotionVector{});
  CHECK(app.state.messages.status == "undid preset " + app.commands.find("mix.preset.happy")->label);
  REQUIRE(app.commands.run("edit.undo"));
  CHECK(app.state.edit.points == all);
  CHECK_FALSE(app.state.face_dirty());
  CHECK_FALSE(app.commands.run("edit.undo"));  // disabled: nothing left

  REQUIRE(app.commands.run("edit.redo"));
  CHECK(app.state.edit.points.size() == all.size() - 1);
  REQUIRE(app.commands.run("edit.redo"));
  CHECK(app.state.edit.mix == happy);
  CHECK_FALSE(app.commands.run("edit.redo"));
}

TEST_CASE("App: a photo opened, annotated by import, saved beside it and opened again") {
  IsolatedConfig config;
  const fs::path photo = copied_photo("app-open-save");
  {
    App app(options({photo.string()}));
    CHECK(app.state.face.image_path == photo);
    CHECK(app.state.edit.points.empty());
    CHECK(app.state.view == View::annotate);  // an incomplete face opens in Annotate
    REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
    CHECK(app.state.edit.points == bundled_points());
    CHECK(app.title() == "face.png * - mien");
    CHECK_FALSE(fs::exists(photo.parent_path() / "face.fcp.json"));
    REQUIRE(app.commands.run("file.save"));
    CHECK(app.state.messages.pending_error.empty());
    CHECK(fs::exists(photo.parent_path() / "face.fcp.json"));
    CHECK(app.title() == "face.png - mien");
    CHECK(app.state.recent.entries().front() == photo.string());
  }
  App again(options({photo.string()}));
  CHECK(again.state.edit.points == bundled_points());
  CHECK(again.state.view == View::mix);
  CHECK_FALSE(again.state.dirty());
}

TEST_CASE("App: files it cannot open or points that do not fit the photo are errors naming the file") {
  IsolatedConfig config;
  const fs::path photo = copied_photo("app-bad-files");
  App app(options({photo.string()}));
  app.commands.run("file.open", (photo.parent_path() / "missing.png").string());
  CHECK(app.state.messages.pending_error.find("missing.png") != std::string::npos);
  CHECK(app.state.face.image_path == photo);  // the open face stays

  // Points far outside the photo (the annotation of a larger one): refused on import.
  app.state.messages.pending_error.clear();
  Annotation far;
  far.points = bundled_points();
  for (Vec2& p : far.points) p *= 4.0;
  const fs::path far_file = photo.parent_path() / "far.json";
  write_annotation(far_file, far);
  app.commands.run("file.import-points", far_file.string());
  CHECK(app.state.messages.pending_error.find(far_file.string() + ": point ") == 0);
  CHECK(app.state.messages.pending_error.find("lies outside") != std::string::npos);
  CHECK(app.state.edit.points.empty());
  CHECK_FALSE(app.state.undo.can_undo());
}

TEST_CASE("App: shortcuts are declared once, menus print them and keys run them") {
  IsolatedConfig config;
  App app(options());
  CHECK(app.commands.find("file.save")->shortcut_text() == "Ctrl+S");
  CHECK(app.commands.find("edit.redo")->shortcut_text() == "Ctrl+Shift+Z / Ctrl+Y");
  CHECK(app.commands.find("view.annotate")->shortcut_text() == "F1");
  CHECK(app.commands.find("edit.remove-last-point")->shortcut_text() == "Backspace");
  CHECK(app.commands.label_with_shortcut("Play", "mix.play") == "Play (P)");
  CHECK(app.commands.bound_to({GLFW_KEY_S, true, true})->name == "file.save-as");
  CHECK(app.commands.bound_to({GLFW_KEY_S, false, false}) == nullptr);

  // A key press runs its command at the next frame's dispatch.
  app.on_key(GLFW_KEY_F1, 0);
  app.dispatch_keys(false, false);
  CHECK(app.state.view == View::annotate);
  // While a text field has focus, plain keys are typing, Ctrl chords still commands.
  app.commands.run("mix.preset.happy");
  app.on_key(GLFW_KEY_F3, 0);
  app.on_key(GLFW_KEY_Z, kModControl);
  app.dispatch_keys(false, true);
  CHECK(app.state.view == View::annotate);
  CHECK(app.state.edit.mix == EmotionVector{});
  REQUIRE(app.key_events().size() == 1);  // F3 left for the panels
  CHECK(app.key_events()[0].key == GLFW_KEY_F3);
  // With a modal open nothing is dispatched.
  app.on_key(GLFW_KEY_Y, kModControl);
  app.dispatch_keys(true, false);
  CHECK(app.state.edit.mix == EmotionVector{});

  // Two commands claiming one chord is a programming error caught at registration.
  Command clash{"x.other", "Other", {{GLFW_KEY_S, true, false}}, [](const std::string&) {}, {}};
  CHECK_THROWS_WITH_AS(app.commands.add(clash), "commands file.save and x.other both claim Ctrl+S", Error);
}

TEST_CASE("App: one slider drag is one undo step, and the state is copied when it starts") {
  IsolatedConfig config;
  App app(options());
  app.begin_frame(0.0);
  // Frame 1: the widget is activated and already moves the value 0 -> 0.3.
  double& happy = app.state.edit.mix[0];
  happy = 0.3;
  app.edit_session("slider happy", true, false, false, [](Editable& e) { e.mix[0] = 0.0; });
  // Frames 2, 3: dragging.
  happy = 0.6;
  app.edit_session("slider happy", false, false, false, [](Editable& e) { e.mix[0] = 0.3; });
  happy = 0.9;
  app.edit_session("slider happy", false, true, true, [](Editable& e) { e.mix[0] = 0.6; });
  REQUIRE(app.state.undo.size() == 1);
  CHECK(app.state.undo.undo_label() == "slider happy");
  app.commands.run("edit.undo");
  CHECK(app.state.edit.mix[0] == 0.0);
  app.commands.run("edit.redo");
  CHECK(app.state.edit.mix[0] == 0.9);
}

TEST_CASE("App: quitting with unsaved work asks first, an --exec script runs after the first frames") {
  IsolatedConfig config;
  AppOptions o = options();
  o.exec = "mix.preset.happy; wait 2; mix.reset; file.quit";
  App app(o);
  int frame = 0;
  auto step = [&] {
    app.begin_frame(0.1 * frame++);
    app.end_frame();
  };
  for (int i = 0; i < 3; ++i) step();
  CHECK(app.state.edit.mix == EmotionVector{});  // the first frames let the layout settle
  step();
  CHECK(app.state.edit.mix[0] > 0);
  step();
  step();
  CHECK(app.state.edit.mix[0] > 0);
  step();  // after the wait: reset, then quit with the face unchanged: no question
  CHECK(app.state.edit.mix == EmotionVector{});
  CHECK(app.should_exit());

  App dirty(options());
  dirty.commands.run("edit.clear-points");
  dirty.commands.run("file.quit");
  CHECK(dirty.unsaved_prompt);
  CHECK_FALSE(dirty.should_exit());
  dirty.commands.run("file.quit-discard");
  CHECK(dirty.should_exit());
}

TEST_CASE("App: unknown or disabled commands in a script are reported") {
  IsolatedConfig config;
  AppOptions o = options();
  o.no_default_face = true;
  o.exec = "no.such.command; file.export-pts /tmp/x.pts";
  App app(o);
  for (int i = 0; i < 4; ++i) {
    app.begin_frame(i);
    app.end_frame();
  }
  CHECK(app.state.messages.pending_error.find("unknown or disabled command 'no.such.command'") != std::string::npos);
  CHECK(app.state.messages.pending_error.find("'file.export-pts'") != std::string::npos);
}

TEST_CASE("App: every completed edit is in the face's journal, a new App offers it, restores it, a save compacts it") {
  IsolatedConfig config;
  const fs::path photo = copied_photo("app-journal");
  const fs::path journal = photo.parent_path() / "face.fcp.journal";
  Shape expected;
  {
    App app(options({photo.string()}));
    app.end_frame();
    CHECK_FALSE(fs::exists(journal));  // no edit yet, no journal
    REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
    app.end_frame();  // the edit is complete: handed to the journal's thread
    app.state.journal.drain();
    REQUIRE(fs::exists(journal));
    for (int k = 0; k < 3; ++k) {
      REQUIRE(app.commands.run("edit.remove-last-point"));
      app.end_frame();
    }
    expected = app.state.edit.points;
    REQUIRE(expected.size() == bundled_points().size() - 3);
    app.state.journal.drain();  // appended and flushed, one record per edit, in order
    const auto r = replay_journal(journal);
    REQUIRE(r);
    CHECK(r->edits == 4);
    CHECK(r->points == expected);
    // The App is destroyed without saving, as a kill would leave it: nothing more is written.
  }
  AppOptions prompt = options({photo.string()});
  prompt.autosave_prompt = true;
  {
    App app(prompt);
    CHECK(app.state.edit.points.empty());  // the (missing) annotation
    REQUIRE(app.state.autosave_offer == journal.string());
    app.restore_autosave();
    CHECK(app.state.edit.points == expected);
    CHECK(app.state.face_dirty());
    // Editing after the restore goes on in the same journal.
    REQUIRE(app.commands.run("edit.remove-last-point"));
    app.end_frame();
    expected = app.state.edit.points;
    app.state.journal.drain();
    auto r = replay_journal(journal);
    REQUIRE(r);
    CHECK(r->edits == 5);
    CHECK(r->points == expected);
    REQUIRE(app.commands.run("file.save"));
    CHECK(app.state.messages.pending_error.empty());
    app.state.journal.drain();
    r = replay_journal(journal);
    REQUIRE(r);
    CHECK(r->edits == 0);  // compacted: one base record, the saved points
    CHECK(r->base == expected);
  }
  App again(prompt);
  CHECK(again.state.autosave_offer.empty());  // saved: nothing to offer
  CHECK(again.state.edit.points == expected);
}
