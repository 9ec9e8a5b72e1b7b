// The app's queue driven headless: several photos on the command line, stepping saves
// the face left (beside the photo, or in the state folder for a read-only folder),
// states and counter follow the edits, start-from-previous, batch export, and a big
// photo opened by a background job with its reduced copy.
#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include <stb/stb_image_write.h>  // declarations only: libstb carries the code

#include "gui/app.h"
#include "gui/photo_preview.h"
#include "gui/queue_export.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/face_set.h"
#include "mien/paths.h"
#include "mien/training_set.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;

namespace {

struct IsolatedDirs {
  IsolatedDirs() {
    dir = mien::test::temp_dir("app-queue-config");
    ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    ::setenv("XDG_STATE_HOME", (dir / "state").c_str(), 1);
  }
  fs::path dir;
};

AppOptions queue_options(std::vector<std::string> files) {
  AppOptions o;
  o.files = std::move(files);
  o.autosave_prompt = false;
  o.autosave = false;
  return o;
}

Shape bundled_face_points() { return read_annotation(asset_path(kDefaultFacePoints)).points; }

/// Three copies of the bundled photo named as London photos, without annotations.
std::vector<std::string> three_photos(const fs::path& dir) {
  std::vector<std::string> out;
  for (const char* name : {"001_neutral.jpg", "001_smile.jpg", "002_neutral.jpg"}) {
    fs::copy_file(asset_path(kDefaultFace), dir / name);
    out.push_back((dir / name).string());
  }
  return out;
}

}  // namespace

TEST_CASE("App queue: several photos are a queue, stepping saves the face left, states and counter follow") {
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-queue-step");
  App app(queue_options(three_photos(dir)));
  REQUIRE(app.state.queue.size() == 3);
  CHECK(app.state.queue.current() == 0);
  CHECK(app.state.face.image_path == dir / "001_neutral.jpg");
  CHECK(app.state.view == View::annotate);
  CHECK(app.state.queue.counter_text() == "0 of 3 done");

  REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
  CHECK(app.state.queue.item(0).state == FaceState::done);
  CHECK_FALSE(fs::exists(dir / "001_neutral.fcp.json"));  // not yet: saved on moving on
  REQUIRE(app.commands.run("queue.next"));
  CHECK(fs::exists(dir / "001_neutral.fcp.json"));
  CHECK(read_annotation(dir / "001_neutral.fcp.json").points == bundled_face_points());
  CHECK(app.state.queue.current() == 1);
  CHECK(app.state.edit.points.empty());
  CHECK_FALSE(app.state.undo.can_undo());  // undo never reaches into the face left

  // Three points on face 2: partly placed, saved on moving back.
  const Shape all = bundled_face_points();
  const Shape three(all.begin(), all.begin() + 3);
  app.record("place");
  app.state.edit.points = three;
  app.points_changed();
  CHECK(app.state.queue.item(1).state == FaceState::partly);
  REQUIRE(app.commands.run("queue.previous"));
  CHECK(read_annotation(dir / "001_smile.fcp.json").points == three);
  CHECK(app.state.edit.points == bundled_face_points());  // face 1 reopened from its file
  CHECK(app.state.queue.counter_text() == "1 of 3 done");
  REQUIRE(app.commands.run("queue.previous"));  // at the first: stays there
  CHECK(app.state.queue.current() == 0);

  // Start from the previous face's points.
  REQUIRE(app.commands.run("queue.start-from", "previous"));
  REQUIRE(app.commands.run("queue.go", "3"));
  CHECK(app.state.edit.points == bundled_face_points());
  CHECK(app.state.face_dirty());  // an edit (undoable), not yet saved
  CHECK(app.state.undo.can_undo());
  REQUIRE(app.commands.run("queue.review"));
  CHECK(app.state.queue.item(2).state == FaceState::reviewed);
  REQUIRE(app.commands.run("queue.next"));  // at the end: saved and still counted
  CHECK(read_annotation(dir / "002_neutral.fcp.json").points == bundled_face_points());
  CHECK(app.state.queue.counter_text() == "2 of 3 done");
  app.commands.run("queue.go", "9");
  CHECK(app.state.messages.pending_error.find("expected 1 to 3") != std::string::npos);
}

TEST_CASE("App queue: in a read-only folder the face left is saved in the state folder") {
  if (::geteuid() == 0) return;  // root writes anywhere: the fallback cannot be seen
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-queue-readonly");
  const auto photos = three_photos(dir);
  fs::permissions(dir, fs::perms::owner_write, fs::perm_options::remove);
  {
    App app(queue_options(photos));
    REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
    REQUIRE(app.commands.run("queue.next"));
    CHECK(app.state.messages.pending_error.empty());
    CHECK_FALSE(fs::exists(dir / "001_neutral.fcp.json"));
    CHECK(fs::exists(app.state.queue.item(0).annotation));
    CHECK(app.state.queue.item(0).annotation.string().find((dirs.dir / "state").string()) == 0);
  }
  fs::permissions(dir, fs::perms::owner_write, fs::perm_options::add);
}

TEST_CASE("App queue: a folder on the command line, batch export as pts, csv (read back by FaceSet) and a set") {
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-queue-export");
  three_photos(dir);
  App app(queue_options({dir.string()}));
  REQUIRE(app.state.queue.size() == 3);
  REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
  REQUIRE(app.commands.run("queue.next"));
  REQUIRE(app.commands.run("file.import-points", asset_path(kDefaultFacePoints).string()));
  // The open face's edits are exported too (saved first).
  REQUIRE(app.commands.run("queue.export-csv", (dir / "out" / "fcp30.csv").string()));
  REQUIRE(app.job.wait());
  CHECK(app.state.messages.pending_error.empty());
  const FaceSet set = FaceSet::load(dir / "out");
  REQUIRE(set.records().size() == 2);  // 002_neutral has no points: skipped
  CHECK(set.find("001", "neutral", "mien")->points == bundled_face_points());
  CHECK(set.find("001", "smile", "mien")->points == bundled_face_points());

  REQUIRE(app.commands.run("queue.export-pts", (dir / "pts").string()));
  REQUIRE(app.job.wait());
  CHECK(read_fcp30(dir / "pts" / "001_smile.pts") == bundled_face_points());
  CHECK_FALSE(fs::exists(dir / "pts" / "002_neutral.pts"));

  REQUIRE(app.commands.run("queue.export-set", (dir / "sets" / "dataset.json").string()));
  REQUIRE(app.job.wait());
  const TrainingSet ts = read_training_set(dir / "sets" / "dataset.json");
  REQUIRE(ts.subjects.size() == 1);
  CHECK(ts.subjects[0].id == "001");
  CHECK(ts.subjects[0].neutral_path == fs::path("../001_neutral.fcp.json"));  // relative to the set
  CHECK(ts.subjects[0].neutral.points == bundled_face_points());
  REQUIRE(ts.subjects[0].expressive.size() == 1);
  CHECK_FALSE(ts.subjects[0].expressive[0].labelled);
  // And the set opens as a queue of its photos.
  REQUIRE(app.commands.run("queue.open-training-set", (dir / "sets" / "dataset.json").string()));
  CHECK(app.state.messages.pending_error.empty());
  CHECK(app.state.queue.size() == 2);
  CHECK(app.state.queue.item(1).photo == dir / "001_smile.jpg");
}

TEST_CASE("queue export: names, an unknown format, and Cancel writes no CSV") {
  CHECK(subject_and_expression("a/001_smile.jpg") == std::pair<std::string, std::string>("001", "smile"));
  CHECK(subject_and_expression("anna.png") == std::pair<std::string, std::string>("anna", "neutral"));
  CHECK(subject_and_expression("_x.png") == std::pair<std::string, std::string>("_x", "neutral"));
  CHECK_THROWS_AS(export_queue({}, "xml", "out", Schema::fcp30()), UsageError);
  const fs::path dir = mien::test::temp_dir("queue-export-cancel");
  write_annotation(dir / "a.fcp.json", Annotation{bundled_face_points(), "a.jpg"});
  const QueueExportReport r = export_queue({{dir / "a.jpg", dir / "a.fcp.json"}}, "csv", dir / "x.csv", Schema::fcp30(),
                                           [](std::size_t, std::size_t, const std::string&) { return false; });
  CHECK(r.cancelled);
  CHECK_FALSE(fs::exists(dir / "x.csv"));
}

TEST_CASE("reduced_copy: the smallest whole factor, each pixel a block's rounded mean") {
  Image big(4100, 10, 1);
  for (int y = 0; y < big.height; ++y)
    for (int x = 0; x < big.width; ++x) big.at(x, y, 0) = static_cast<std::uint8_t>((x % 3) * 100);
  const Image r = reduced_copy(big, 2048);
  CHECK(r.width == 1366);  // factor 3: 4100 / 3
  CHECK(r.height == 3);
  CHECK(r.at(0, 0, 0) == 100);  // (0 + 100 + 200) * 3 rows / 9
  CHECK(reduced_copy(Image(2048, 100, 3), 2048).empty());  // fits already
}

TEST_CASE("App: a large photo opens in a background job, drawn from its reduced copy") {
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-large");
  Image big(2600, 2600, 3);
  std::uint32_t x = 2463534242u;  // xorshift32: noise, which PNG cannot compress
  for (auto& p : big.pixels) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    p = static_cast<std::uint8_t>(x >> 24);
  }
  save_png(dir / "big.png", big);  // noise does not compress: well over 1 MB
  REQUIRE(is_large_photo_file(dir / "big.png"));
  AppOptions o = queue_options({});
  o.no_default_face = true;
  App app(o);
  app.open_path(dir / "big.png");
  CHECK(app.job.running());
  CHECK_FALSE(app.state.face.has_image());  // not yet: the window would keep drawing
  REQUIRE(app.job.wait());
  CHECK(app.state.face.image.width == 2600);
  CHECK(app.state.face.display.width == 1300);  // factor 2
  CHECK(app.state.face.display_factor == 2);
  CHECK(&app.state.face.shown() == &app.state.face.display);
}

namespace {

/// A smooth 4000 x 4000 JPEG (stb, quality 85): a preview at 1/4 (1000 x 1000), and a
/// full decode of a second or so, long after the preview has landed.
fs::path write_big_jpeg(const fs::path& dir, const std::string& name) {
  const int side = 4000;
  Image img(side, side, 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<std::uint8_t>((x / 16 + y / 16 * (c + 1)) & 0xff);
  std::string bytes;
  stbi_write_jpg_to_func(
      [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), static_cast<std::size_t>(size)); },
      &bytes, side, side, 3, img.pixels.data(), 85);
  std::ofstream(dir / name, std::ios::binary) << bytes;
  return dir / name;
}

/// Polls the app's job (as the window does each frame) until `done` or the job ends.
template <class Done>
bool poll_until(App& app, Done done) {
  for (int i = 0; i < 20000 && app.job.running(); ++i) {
    app.poll_jobs();
    if (done()) return true;
    ::usleep(1000);
  }
  app.poll_jobs();
  return done();
}

}  // namespace

TEST_CASE("App: a large JPEG is open on its 1/4 preview at once, points placed on it stay when the photo arrives") {
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-large-jpeg");
  const fs::path photo = write_big_jpeg(dir, "big.jpg");
  AppOptions o = queue_options({});
  o.no_default_face = true;
  App app(o);
  app.open_photo_in_background(photo);
  REQUIRE(poll_until(app, [&] { return app.state.face.loading(); }));  // the preview, before the photo
  const FaceDocument& f = app.state.face;
  CHECK(f.width() == 4000);
  CHECK(f.height() == 4000);
  CHECK(f.image.empty());
  CHECK(f.display.width == 1000);  // 1/4: the first of 1/2, 1/4, 1/8 within kPreviewMaxSide
  CHECK(f.display_factor == 4);
  CHECK(app.state.view == View::annotate);
  CHECK(app.job.running());
  // A click on the preview places a point in the photo's pixels (annotate_panel.cpp).
  app.record("place point 0");
  app.state.edit.points = {Vec2(1234.5, 2345.25)};
  app.points_changed();

  REQUIRE(app.job.wait());
  app.poll_jobs();
  CHECK_FALSE(f.loading());
  CHECK(f.image.width == 4000);
  CHECK(f.display.width == 2000);  // the reduced copy (factor 2) replaces the preview
  CHECK(f.display_factor == 2);
  CHECK(f.image_path == fs::absolute(photo).lexically_normal());
  REQUIRE(app.state.edit.points.size() == 1);
  CHECK(app.state.edit.points[0] == Vec2(1234.5, 2345.25));
  CHECK(app.state.undo.can_undo());  // the step made on the preview is still undoable
}

TEST_CASE("App: cancelling a large JPEG's load closes its preview") {
  IsolatedDirs dirs;
  const fs::path dir = mien::test::temp_dir("app-large-cancel");
  const fs::path photo = write_big_jpeg(dir, "big.jpg");
  AppOptions o = queue_options({});
  o.no_default_face = true;
  App app(o);
  app.open_photo_in_background(photo);
  REQUIRE(poll_until(app, [&] { return app.state.face.loading(); }));
  app.job.cancel();
  CHECK(poll_until(app, [&] { return !app.job.running(); }));
  CHECK_FALSE(app.state.face.has_image());
  CHECK(app.state.messages.status == "Open big.jpg: cancelled");
}
