// The queue states the points cannot tell (auto-placed, reviewed) across restarts
// (queue_state_file.h): recorded beside the photos, restored for the annotation they
// were recorded for and for no other; and the app's quit question chaining the saves.
#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gui/app.h"
#include "gui/queue_state_file.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/training_set.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;

namespace {

Shape shifted_points(std::size_t n, double shift = 0.0) {
  Shape s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(Vec2(10.0 + static_cast<double>(i) + shift, 20.0 + 3.0 * static_cast<double>(i)));
  return s;
}

/// Four photos, the first three with complete annotations.
fs::path folder_of_faces(const std::string& name) {
  const fs::path dir = mien::test::temp_dir(name);
  for (const char* stem : {"a", "b", "c", "d"}) std::ofstream(dir / (std::string(stem) + ".jpg")) << "x";
  for (const char* stem : {"a", "b", "c"})
    write_annotation(dir / (std::string(stem) + ".fcp.json"), Annotation{shifted_points(30), std::string(stem) + ".jpg"});
  return dir;
}

struct IsolatedState {
  IsolatedState() {
    dir = mien::test::temp_dir("queue-state-config");
    ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    ::setenv("XDG_STATE_HOME", (dir / "state").c_str(), 1);
  }
  fs::path dir;
};

}  // namespace

TEST_CASE("Queue states: auto-placed and reviewed come back in a new queue over the same folder") {
  IsolatedState iso;
  const fs::path dir = folder_of_faces("queue-state-restore");
  {
    FaceQueue q = FaceQueue::from_folder(dir, Schema::fcp30());
    REQUIRE(q.size() == 4);
    q.mark_auto_placed(0, 30);
    REQUIRE(q.toggle_reviewed(1));
    QueueStateFile file;
    CHECK(file.save(q).empty());
  }
  const fs::path path = dir / "mien-queue.json";
  REQUIRE(fs::exists(path));
  CHECK(queue_state_path(dir) == path);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  CHECK(j["format"] == "mien-queue-state");
  REQUIRE(j["faces"].size() == 2);  // only what the points cannot tell
  CHECK(j["faces"][0]["photo"] == "a.jpg");
  CHECK(j["faces"][0]["state"] == "auto-placed");
  CHECK(j["faces"][1]["state"] == "reviewed");

  FaceQueue again = FaceQueue::from_folder(dir, Schema::fcp30());
  CHECK(again.item(0).state == FaceState::done);  // before the restore: what the points say
  QueueStateFile file;
  CHECK(file.restore(again) == 2);
  CHECK(again.item(0).state == FaceState::auto_placed);
  CHECK(again.item(1).state == FaceState::reviewed);
  CHECK(again.item(2).state == FaceState::done);
  CHECK(again.item(3).state == FaceState::empty);
  CHECK(again.counter_text() == "2 of 4 done");  // reviewed counts, auto-placed does not
}

TEST_CASE("Queue states: a state recorded for other points is not applied, a damaged file is none") {
  IsolatedState iso;
  const fs::path dir = folder_of_faces("queue-state-stale");
  {
    FaceQueue q = FaceQueue::from_folder(dir, Schema::fcp30());
    q.mark_auto_placed(0, 30);
    REQUIRE(q.toggle_reviewed(1));
    REQUIRE(QueueStateFile().save(q).empty());
  }
  // Another program moves b's points: "reviewed" was about the old ones.
  write_annotation(dir / "b.fcp.json", Annotation{shifted_points(30, 2.0), "b.jpg"});
  FaceQueue q = FaceQueue::from_folder(dir, Schema::fcp30());
  CHECK(QueueStateFile().restore(q) == 1);
  CHECK(q.item(0).state == FaceState::auto_placed);
  CHECK(q.item(1).state == FaceState::done);

  std::ofstream(dir / "mien-queue.json") << "{ not json";
  FaceQueue damaged = FaceQueue::from_folder(dir, Schema::fcp30());
  CHECK(QueueStateFile().restore(damaged) == 0);
  CHECK(damaged.item(0).state == FaceState::done);
}

TEST_CASE("Queue states: a queue of some of a folder's photos keeps the others' records, nothing to keep, no file") {
  IsolatedState iso;
  const fs::path dir = folder_of_faces("queue-state-share");
  {
    FaceQueue all = FaceQueue::from_folder(dir, Schema::fcp30());
    REQUIRE(all.toggle_reviewed(2));
    REQUIRE(QueueStateFile().save(all).empty());
  }
  {
    FaceQueue two = FaceQueue::from_photos({dir / "a.jpg", dir / "b.jpg"}, Schema::fcp30());
    REQUIRE(two.toggle_reviewed(0));
    QueueStateFile file;
    file.restore(two);
    REQUIRE(file.save(two).empty());
  }
  FaceQueue all = FaceQueue::from_folder(dir, Schema::fcp30());
  CHECK(QueueStateFile().restore(all) == 2);
  CHECK(all.item(0).state == FaceState::reviewed);
  CHECK(all.item(2).state == FaceState::reviewed);  // not in the second queue: kept

  const fs::path none = folder_of_faces("queue-state-none");
  FaceQueue plain = FaceQueue::from_folder(none, Schema::fcp30());
  CHECK(QueueStateFile().save(plain).empty());
  CHECK_FALSE(fs::exists(none / "mien-queue.json"));
}

TEST_CASE("App queue: a face marked reviewed is reviewed again after a restart") {
  IsolatedState iso;
  const fs::path dir = folder_of_faces("queue-state-app");
  AppOptions o;
  o.files = {dir.string()};
  o.autosave_prompt = false;
  o.autosave = false;
  {
    App app(o);
    REQUIRE(app.state.queue.size() == 4);
    REQUIRE(app.queue_go(1));
    REQUIRE(app.commands.run("queue.review", ""));
    CHECK(app.state.queue.item(1).state == FaceState::reviewed);
  }
  App again(o);
  REQUIRE(again.state.queue.size() == 4);
  CHECK(again.state.queue.item(1).state == FaceState::reviewed);
  CHECK(again.state.queue.item(0).state == FaceState::done);
  const auto& log = again.state.messages.log;
  CHECK(std::any_of(log.begin(), log.end(), [](const std::string& m) { return m.find("(1 auto-placed or reviewed, as left)") != std::string::npos; }));
}

TEST_CASE("App: quitting with three unsaved documents asks once, Save all asks for each file in turn, then quits") {
  IsolatedState iso;
  const fs::path dir = mien::test::temp_dir("quit-save-all");
  fs::copy_file(asset_path(kDefaultFace), dir / "face.jpg");
  AppOptions o;
  o.files = {(dir / "face.jpg").string()};
  o.autosave_prompt = false;
  o.autosave = false;
  App app(o);
  REQUIRE(app.state.face.has_image());
  app.record("place");
  app.state.edit.points = shifted_points(30);  // the annotation: saved beside the photo without a question
  app.points_changed();
  app.state.training_doc.loaded = true;  // a training set never saved: its file is asked for
  app.state.edit.training = read_training_set(asset_path(kDefaultTrainingSet), Schema::fcp30());
  ++app.state.edit.training_revision;
  app.state.model.model = load_model(asset_path(kDefaultModel));
  app.state.model.unsaved = true;  // a trained model: its file is asked for
  REQUIRE(app.state.dirty());

  REQUIRE(app.commands.run("file.quit", ""));
  CHECK(app.unsaved_prompt);  // one question for all three
  CHECK_FALSE(app.should_exit());
  app.save_all_and_quit();
  CHECK(fs::exists(dir / "face.fcp.json"));  // saved at once
  REQUIRE(app.dialog.is_open());             // the training set's file
  CHECK_FALSE(app.should_exit());
  app.dialog.choose(dir / "set.json");
  app.end_frame();
  CHECK(fs::exists(dir / "set.json"));
  REQUIRE(app.dialog.is_open());  // then the model's
  CHECK_FALSE(app.should_exit());
  app.dialog.choose(dir / "model.json");
  app.end_frame();
  CHECK(fs::exists(dir / "model.json"));
  CHECK_FALSE(app.state.dirty());
  CHECK(app.should_exit());
}

TEST_CASE("App: Save all stops without quitting when a file dialog is cancelled") {
  IsolatedState iso;
  AppOptions o;
  o.autosave_prompt = false;
  o.autosave = false;
  o.no_default_face = true;
  App app(o);
  app.state.model.model = load_model(asset_path(kDefaultModel));
  app.state.model.unsaved = true;
  app.save_all_and_quit();
  REQUIRE(app.dialog.is_open());
  app.dialog.cancel();
  app.end_frame();
  CHECK_FALSE(app.should_exit());
  CHECK_FALSE(app.saving_to_quit());
  CHECK_FALSE(app.dialog.is_open());  // not asked again
  CHECK(app.state.messages.status == "not quitting: the model is not saved");
  CHECK(app.state.model.unsaved);
}
