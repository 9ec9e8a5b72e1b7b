// The app headless (issue 13 items 3-4): training from real labels (three London
// smiles all labelled happy=1), Mix and Teach on the subject's neutral whatever was
// annotated last, the Train panel's defaults, Ctrl+S per view, the unsaved trained
// model at quit, the bundled model one command away, Ctrl+D, the status statistics
// and the side panel's width.
#include <cstdlib>

#include "gui/app.h"
#include "gui/point_labels.h"
#include "gui/side_panel.h"
#include "gui/status_bar.h"
#include "detect/landmark_detector.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/face_set.h"
#include "mien/paths.h"
#include "isolated_config.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;
using mien::test::IsolatedConfig;

namespace {

AppOptions training_options(std::vector<std::string> files = {}) {
  AppOptions o;
  o.files = std::move(files);
  o.autosave_prompt = false;
  o.autosave = false;
  return o;
}

/// London photo <subject>_<expression>.jpg copied into `dir` with its annotation (dlib row).
fs::path london(const fs::path& data, const fs::path& dir, const std::string& subject, const std::string& expression) {
  static const FaceSet set = FaceSet::load(data / "london");
  const FaceRecord* r = set.find(subject, expression, "dlib");
  INFO(subject << " " << expression << " in " << set.records().size() << " records of " << set.dir().string());
  REQUIRE(r != nullptr);
  const fs::path photo = dir / (subject + "_" + expression + ".jpg");
  fs::copy_file(set.image_path(*r), photo, fs::copy_options::overwrite_existing);
  Annotation a;
  a.image = photo.filename();
  a.points = r->points;
  write_annotation(dir / (subject + "_" + expression + ".fcp.json"), a);
  return photo;
}

/// A training set of the subjects' neutral + smile photos, every smile labelled happy=1.
void smiles_set(App& app, const fs::path& data, const fs::path& dir, std::initializer_list<const char*> subjects) {
  REQUIRE(app.commands.run("train.new"));
  int i = 0;
  for (const char* s : subjects) {
    REQUIRE(app.commands.run("train.add-subject", london(data, dir, s, "neutral").string()));
    REQUIRE(app.commands.run("train.add-expressive", london(data, dir, s, "smile").string()));
    REQUIRE(app.commands.run("train.label", std::to_string(i++) + " 0 happy=1"));
  }
  REQUIRE(app.state.messages.pending_error.empty());
}

}  // namespace

TEST_CASE("App: three London smiles labelled happy=1 train on the panel's defaults, averaged into one sample") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-smiles");
  App app(training_options());
  CHECK(app.train_panel.kind == "additive");  // the documented defaults
  CHECK(app.train_panel.automatic_sigma);
  CHECK(app.train_panel.average_duplicates);
  smiles_set(app, *data, dir, {"001", "002", "004"});
  for (int e = 0; e < 6; ++e) CHECK(app.state.edit.training.subjects[2].expressive[0].emotion[e] == (e == 0 ? 1.0 : 0.0));

  REQUIRE(app.commands.run("train.run"));
  REQUIRE(app.job.wait());  // training is a background job (background_job.h)
  REQUIRE(app.state.messages.pending_error.empty());
  REQUIRE(app.state.model.model != nullptr);
  CHECK(app.state.model.model->kind() == "additive");
  CHECK(app.state.model.samples == 1);
  REQUIRE(!app.state.model.notes.empty());
  CHECK(app.state.model.notes.front() == "3 photos labelled happy=1 averaged into one sample");
  CHECK(app.state.model.label == "trained additive (unsaved)");

  // The trained model drives Mix: at happy=1 the mouth corners of the open face move.
  const Shape neutral = app.state.mix_points();
  const Shape smile = app.state.model.model->synthesize(neutral, {1, 0, 0, 0, 0, 0});
  CHECK(glm::length(smile[18] - neutral[18]) > 2.0);

  // Unticked, the same set is refused (an interpolating model: one output per input).
  app.train_panel.average_duplicates = false;
  app.train_panel.kind = "rbn1";
  app.commands.run("train.run");
  const auto refused = app.job.wait();
  REQUIRE(refused);
  CHECK(refused->kind == JobOutcome::Kind::failed);
  CHECK(refused->error.find("same emotion vector") != std::string::npos);
  app.state.messages.pending_error.clear();
}

TEST_CASE("App: quitting with an unsaved trained model asks, the bundled model is one command away") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-model-quit");
  App app(training_options());
  smiles_set(app, *data, dir, {"006", "008"});
  REQUIRE(app.commands.run("train.save-as", (dir / "training.json").string()));
  REQUIRE(app.commands.run("train.run"));
  REQUIRE(app.job.wait());
  CHECK(app.state.model.unsaved);
  CHECK(app.title().find("(model *)") != std::string::npos);
  app.commands.run("file.quit");
  CHECK(app.unsaved_prompt);
  CHECK_FALSE(app.should_exit());
  app.unsaved_prompt = false;

  // Saving the model clears it; so does going back to the bundled one.
  REQUIRE(app.commands.run("model.save", (dir / "trained.json").string()));
  CHECK(fs::exists(dir / "trained.json"));
  CHECK_FALSE(app.state.model.unsaved);
  REQUIRE(app.commands.run("train.run"));
  REQUIRE(app.job.wait());
  CHECK(app.state.model.unsaved);
  REQUIRE(app.commands.run("model.use-bundled"));
  CHECK(app.state.model.label == fs::path(kDefaultModel).filename().string() + " (bundled)");
  CHECK(app.state.model.model->kind() == "additive");
  CHECK_FALSE(app.state.model.unsaved);
  REQUIRE(app.commands.run("model.use-bundled-rbn1"));
  CHECK(app.state.model.model->kind() == "rbn1");
  app.commands.run("file.quit");
  CHECK(app.should_exit());
}

TEST_CASE("App: Mix and Teach warp the subject's neutral after Annotate opened its smile") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-mix-neutral");
  App app(training_options());  // the bundled face is open first
  smiles_set(app, *data, dir, {"004"});
  const Shape neutral_points = app.state.edit.training.subjects[0].neutral.points;

  app.open_training_photo(0, 0);  // the Train view's Annotate button on 004_smile.jpg
  REQUIRE(app.state.messages.pending_error.empty());
  CHECK(app.state.view == View::annotate);
  CHECK(app.state.face.image_path.filename() == "004_smile.jpg");
  CHECK(app.state.mix_face().image_path.filename() == "004_neutral.jpg");
  CHECK(app.state.mix_face().image.width == 675);
  CHECK(app.state.mix_face().image_revision != app.state.face.image_revision);
  CHECK(app.state.mix_points() == neutral_points);
  CHECK(app.state.edit.points != neutral_points);  // Annotate edits the smile
  CHECK(app.state.mix_complete());
  // Edits to the smile leave Mix's points alone; edits to the neutral reach them.
  app.commands.run("edit.remove-last-point");
  CHECK(app.state.mix_points() == neutral_points);
  app.open_training_photo(0, -1);
  CHECK(&app.state.mix_face() == &app.state.face);
  CHECK(app.state.mix_face().image_path.filename() == "004_neutral.jpg");
  // Any other photo opened: Mix follows it.
  app.open_path(asset_path(kDefaultFace));
  CHECK(app.state.mix_face().image_path.filename() == fs::path(kDefaultFace).filename());
  CHECK(app.state.mix_points() == app.state.edit.points);
}

TEST_CASE("App: Ctrl+S saves what the current view edits and nothing else") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-save-view");
  App app(training_options());
  smiles_set(app, *data, dir, {"009"});
  app.open_training_photo(0, 0);
  app.commands.run("edit.remove-last-point");
  REQUIRE(app.state.face_dirty());
  REQUIRE(app.state.training_dirty());
  REQUIRE(app.state.view == View::annotate);

  app.on_key(GLFW_KEY_S, kModControl);
  app.dispatch_keys(false, false);
  CHECK_FALSE(app.state.face_dirty());
  CHECK(read_annotation(dir / "009_smile.fcp.json").points.size() == 29);
  CHECK(app.state.training_dirty());  // not this view's
  CHECK_FALSE(app.dialog.is_open());  // no "Save training set" question in Annotate

  app.commands.run("view.train");
  app.commands.run("edit.remove-last-point");  // the face is dirty again, Train does not save it
  app.commands.run("file.save");
  CHECK(app.dialog.is_open());  // never saved: where to?
  CHECK(app.state.face_dirty());
}

TEST_CASE("App: Ctrl+D auto-places all points, over 0/30 and, after asking, over 30/30") {
  if (!detect::detection_available()) {
    MESSAGE("SKIPPED: built without dlib");
    return;
  }
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-ctrl-d");
  fs::copy_file(asset_path(kDefaultFace), dir / "face.jpg");
  App app(training_options({(dir / "face.jpg").string()}));
  REQUIRE(app.state.edit.points.empty());
  app.on_key(GLFW_KEY_D, kModControl);
  app.dispatch_keys(false, false);
  REQUIRE(app.job.wait());  // auto-place is a background job
  REQUIRE(app.state.edit.points.size() == 30);
  CHECK(app.state.messages.status.find("replacing") == std::string::npos);  // nothing was placed before
  const Shape first = app.state.edit.points;
  const Shape bundled = read_annotation(asset_path(kDefaultFacePoints)).points;
  for (std::size_t i = 0; i < 30; ++i) CHECK(glm::length(first[i] - bundled[i]) < 3.0);  // dlib's, eye-checked
  app.state.edit.points[5] += Vec2(20, 0);
  const Shape corrected = app.state.edit.points;
  // Over placed points Ctrl+D asks first (the chrome's "Replace the placed points?"):
  // nothing runs, nothing changes until the user says Replace.
  app.on_key(GLFW_KEY_D, kModControl);
  app.dispatch_keys(false, false);
  CHECK(app.auto_place_prompt);
  CHECK_FALSE(app.job.running());
  CHECK(app.state.edit.points == corrected);
  app.auto_place_prompt = false;
  REQUIRE(app.commands.run("edit.auto-place", "replace"));  // what the modal's Replace runs
  REQUIRE(app.job.wait());
  CHECK(app.state.edit.points == first);
  CHECK(app.state.undo.undo_label() == "auto-place points");
  // Over placed points the message says they were replaced and how to get them back.
  CHECK(app.state.messages.status.find("replacing the 30 placed before (Ctrl+Z brings them back)") != std::string::npos);
}

TEST_CASE("App: the status statistics count the points as they are placed") {
  IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-status");
  fs::copy_file(asset_path(kDefaultFace), dir / "face.jpg");
  App app(training_options({(dir / "face.jpg").string()}));
  CHECK(status_statistics(app).rfind("points 0/30  |  frame", 0) == 0);
  CHECK(app.state.messages.status == "opened face.jpg");  // no count to go stale
  REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
  CHECK(status_statistics(app).rfind("points 30/30", 0) == 0);
  // No warp drawn (headless): no "while warping" averages.
  CHECK(status_statistics(app).find("while warping") == std::string::npos);
  app.state.view = View::mix;
  CHECK(status_statistics(app).rfind("frame ", 0) == 0);
}

TEST_CASE("SidePanelLayout: the panel never takes more than 40% of the window, collapsed it takes nothing") {
  SidePanelLayout side;
  CHECK(side.effective_width(1280) == 350.0f);
  CHECK(side.effective_width(640) == doctest::Approx(256.0f));
  CHECK(side.effective_width(320) == doctest::Approx(128.0f));
  side.width = 20;  // dragged narrow: the minimum
  CHECK(side.effective_width(1280) == SidePanelLayout::kMinWidth);
  side.collapsed = true;
  CHECK(side.effective_width(1280) == 0.0f);
}

TEST_CASE("display_contours: the lip contours of the schema, each brow a chain, each eye a loop") {
  const auto edges = display_contours(Schema::fcp30());
  auto has = [&](int a, int b) {
    for (const auto& [x, y] : edges)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  CHECK(edges.size() == Schema::fcp30().contour_edges().size() + 16);  // 4 + 4 brow segments, 4 + 4 eye segments
  CHECK(has(0, 1));
  CHECK(has(3, 4));
  CHECK_FALSE(has(4, 5));  // the two brows are not joined
  CHECK(has(10, 11));
  CHECK(has(13, 10));  // the eye loop closes
  CHECK(has(16, 17));
  CHECK(has(17, 14));
  CHECK(has(18, 19));  // the lips (assets/fcp30.json "contours")
  CHECK(has(28, 29));
}
