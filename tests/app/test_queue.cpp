// The face queue's rules (queue_model.h) on real files: which photos, where their
// annotations go, the states and the "N of M done" counter.
#include <fstream>

#include "gui/documents.h"
#include "gui/queue_model.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;

namespace {
Shape points(std::size_t n) {
  Shape s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(Vec2(10.0 + static_cast<double>(i), 20.0));
  return s;
}
void touch(const fs::path& p) { std::ofstream(p) << "x"; }
}  // namespace

TEST_CASE("FaceQueue: a folder's photos sorted by name, with the state their annotations give") {
  const fs::path dir = mien::test::temp_dir("queue-folder");
  for (const char* name : {"c.jpg", "a.png", "b.JPEG", "notes.txt", "d.jpg"}) touch(dir / name);
  fs::create_directories(dir / "sub.jpg");  // a folder named like a photo is not one
  write_annotation(dir / "a.fcp.json", Annotation{points(30), "a.png"});
  write_annotation(dir / "b.fcp.json", Annotation{points(12), "b.JPEG"});
  const FaceQueue q = FaceQueue::from_folder(dir, Schema::fcp30());
  REQUIRE(q.size() == 4);
  CHECK(q.item(0).photo == dir / "a.png");
  CHECK(q.item(1).photo == dir / "b.JPEG");
  CHECK(q.item(2).photo == dir / "c.jpg");
  CHECK(q.item(3).photo == dir / "d.jpg");
  CHECK(q.item(0).annotation == dir / "a.fcp.json");
  CHECK(q.item(0).state == FaceState::done);
  CHECK(q.item(1).state == FaceState::partly);
  CHECK(q.item(1).points == 12);
  CHECK(q.item(2).state == FaceState::empty);
  CHECK(q.counter_text() == "1 of 4 done");
  CHECK(q.current() == -1);
}

TEST_CASE("FaceQueue: the PNGs mien wrote into the folder (exports) are not faces to annotate") {
  const fs::path dir = mien::test::temp_dir("queue-outputs");
  const Image pixels(8, 6, 3, 128);
  save_png(dir / "exported_mix.png", pixels);
  save_png(dir / "frame_000.png", pixels);
  touch(dir / "face.jpg");
  FaceQueue q = FaceQueue::from_folder(dir, Schema::fcp30());
  REQUIRE(q.size() == 1);
  CHECK(q.item(0).photo == dir / "face.jpg");
  CHECK(q.left_out_outputs() == 2);
  // Only mien's outputs: still an error, and it says why the folder looked empty.
  fs::remove(dir / "face.jpg");
  CHECK_THROWS_WITH_AS(FaceQueue::from_folder(dir, Schema::fcp30()),
                       doctest::Contains("only 2 images mien made"), FileError);
}

TEST_CASE("FaceQueue: an empty or missing folder is a FileError naming it") {
  const fs::path dir = mien::test::temp_dir("queue-none");
  touch(dir / "readme.txt");
  CHECK_THROWS_WITH_AS(FaceQueue::from_folder(dir, Schema::fcp30()),
                       doctest::Contains("holds no photo"), FileError);
  CHECK_THROWS_WITH_AS(FaceQueue::from_folder(dir / "nope", Schema::fcp30()), doctest::Contains("nope"), FileError);
}

TEST_CASE("FaceQueue: next / previous stop at the ends, next unfinished wraps") {
  const fs::path dir = mien::test::temp_dir("queue-step");
  std::vector<fs::path> photos;
  for (const char* name : {"1.jpg", "2.jpg", "3.jpg", "2.jpg"}) photos.push_back(dir / name);
  FaceQueue q = FaceQueue::from_photos(photos, Schema::fcp30());
  REQUIRE(q.size() == 3);  // the duplicate dropped
  CHECK(q.next() == 0u);  // nothing open yet: the first
  CHECK_FALSE(q.previous());
  q.set_current(0);
  CHECK(q.next() == 1u);
  CHECK_FALSE(q.previous());
  q.set_current(2);
  CHECK_FALSE(q.next());
  CHECK(q.previous() == 1u);
  q.update_points(0, 30, 30);
  CHECK(q.next_unfinished() == 1u);  // wrapped past the end, skipped the done face 0
  q.update_points(1, 30, 30);
  q.update_points(2, 30, 30);
  CHECK_FALSE(q.next_unfinished());
}

TEST_CASE("FaceQueue: auto-placed until seen, done, reviewed, edits move a face between states") {
  const fs::path dir = mien::test::temp_dir("queue-states");
  FaceQueue q = FaceQueue::from_photos({dir / "a.jpg", dir / "b.jpg"}, Schema::fcp30());
  q.mark_auto_placed(0, 30);
  CHECK(q.item(0).state == FaceState::auto_placed);
  CHECK(q.finished() == 0);  // nobody has checked the detector's points yet
  q.mark_seen(0);
  CHECK(q.item(0).state == FaceState::done);
  CHECK(q.counter_text() == "1 of 2 done");
  CHECK(q.toggle_reviewed(0));
  CHECK(q.item(0).state == FaceState::reviewed);
  q.update_points(0, 30, 30);  // a moved point keeps the review
  CHECK(q.item(0).state == FaceState::reviewed);
  q.update_points(0, 29, 30);  // removing one does not
  CHECK(q.item(0).state == FaceState::partly);
  CHECK_FALSE(q.toggle_reviewed(0));  // an incomplete face cannot be reviewed
  q.update_points(0, 0, 30);
  CHECK(q.item(0).state == FaceState::empty);
  q.mark_seen(1);  // seeing an empty face does not finish it
  CHECK(q.item(1).state == FaceState::empty);
  CHECK(q.count(FaceState::empty) == 2);
  CHECK(q.find(dir / "b.jpg") == 1u);
  CHECK_FALSE(q.find(dir / "c.jpg"));
}

TEST_CASE("FaceQueue: a training set's photos, neutral then expressive, paths relative to the set") {
  const fs::path dir = mien::test::temp_dir("queue-set");
  fs::create_directories(dir / "anna");
  touch(dir / "anna" / "neutral.jpg");
  touch(dir / "anna" / "happy.jpg");
  TrainingSet set;
  Subject s;
  s.id = "anna";
  s.neutral_path = "anna/neutral.fcp.json";
  s.neutral = Annotation{points(30), "neutral.jpg"};
  ExpressiveEntry e;
  e.annotation_path = "anna/happy.fcp.json";
  e.annotation = Annotation{{}, "happy.jpg"};
  s.expressive.push_back(e);
  set.subjects.push_back(s);
  write_annotation(dir / "anna" / "neutral.fcp.json", s.neutral);
  const FaceQueue q = FaceQueue::from_training_set(set, dir / "set.json", Schema::fcp30());
  REQUIRE(q.size() == 2);
  CHECK(q.item(0).photo == dir / "anna" / "neutral.jpg");
  CHECK(q.item(0).annotation == dir / "anna" / "neutral.fcp.json");
  CHECK(q.item(0).state == FaceState::done);
  CHECK(q.item(1).photo == dir / "anna" / "happy.jpg");
  CHECK(q.item(1).state == FaceState::empty);
  CHECK_THROWS_AS(FaceQueue::from_training_set(TrainingSet{}, dir / "set.json", Schema::fcp30()), FileError);
}
