// The small parts the app is made of, without a window: command scripts, undo, flags,
// presets, file kinds and names, recent files, loading and saving a face. (App itself:
// test_app.cpp; the window: tests/gui under Xvfb.)
#include <fstream>

#include "gui/app_options.h"
#include "gui/commands.h"
#include "gui/documents.h"
#include "gui/presets.h"
#include "gui/recent_files.h"
#include "gui/undo_stack.h"
#include "mien/error.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;

namespace {
void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST_CASE("split_script: steps split on semicolons, the first word is the command, the rest its argument") {
  const auto steps = split_script("  mix.preset.happy ; app.screenshot /tmp/a b.png;;wait 3 ");
  REQUIRE(steps.size() == 3);
  CHECK(steps[0] == std::pair<std::string, std::string>("mix.preset.happy", ""));
  CHECK(steps[1] == std::pair<std::string, std::string>("app.screenshot", "/tmp/a b.png"));
  CHECK(steps[2] == std::pair<std::string, std::string>("wait", "3"));
  CHECK(split_script("").empty());
}

TEST_CASE("CommandRegistry runs enabled commands only and reports the others") {
  CommandRegistry r;
  std::string got;
  bool enabled = false;
  r.add({"a.run", "Run", {}, [&](const std::string& arg) { got += "a(" + arg + ")"; }, {}});
  r.add({"b.gated", "Gated", {}, [&](const std::string&) { got += "b"; }, [&] { return enabled; }});
  CHECK(r.run("a.run", "x"));
  CHECK_FALSE(r.run("b.gated"));
  CHECK_FALSE(r.run("nope"));
  enabled = true;
  const auto failed = r.run_script("a.run 1; nope; b.gated");
  CHECK(got == "a(x)a(1)b");
  REQUIRE(failed.size() == 1);
  CHECK(failed[0] == "nope");
}

TEST_CASE("UndoStack swaps whole states and a new edit clears redo") {
  UndoStack<int> undo;
  int state = 0;
  undo.push(state, "one");
  state = 1;
  undo.push(state, "two");
  state = 2;
  CHECK(undo.undo_label() == "two");
  CHECK(undo.undo(state));
  CHECK(state == 1);
  CHECK(undo.undo(state));
  CHECK(state == 0);
  CHECK_FALSE(undo.undo(state));
  CHECK(undo.redo(state));
  CHECK(state == 1);
  undo.push(state, "three");  // editing after an undo drops the redo branch
  state = 5;
  CHECK_FALSE(undo.can_redo());
  CHECK(undo.undo(state));
  CHECK(state == 1);
}

TEST_CASE("parse_app_options: files, flags, and errors for bad ones") {
  const AppOptions o = parse_app_options({"face.png", "--window-size", "1024x700", "--no-autosave-prompt",
                                          "--print-layout", "l.json", "--view", "teach", "set.json"});
  CHECK(o.files == std::vector<std::string>{"face.png", "set.json"});
  CHECK(o.window_width == 1024);
  CHECK(o.window_height == 700);
  CHECK_FALSE(o.autosave_prompt);
  CHECK(o.autosave);
  CHECK(o.layout_file == "l.json");
  CHECK(o.start_view == "teach");
  CHECK_THROWS_AS(parse_app_options({"--window-size", "1024"}), UsageError);
  CHECK_THROWS_AS(parse_app_options({"--window-size", "0x10"}), UsageError);
  CHECK_THROWS_AS(parse_app_options({"--print-layout"}), UsageError);
  CHECK_THROWS_AS(parse_app_options({"--frobnicate"}), UsageError);
}

TEST_CASE("figure2_presets: the paper's Figure 2 cases") {
  const auto& p = figure2_presets();
  REQUIRE(p.size() == 6 + 5 + 5);
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    EmotionVector e{};
    e[i] = 1.0;
    CHECK(p[i].id == std::string(kEmotionNames[i]));
    CHECK(p[i].emotion == e);
  }
  CHECK(p[6].id == "happy-1.0");
  CHECK(p[10].id == "happy-0.6");
  CHECK(p[10].emotion == EmotionVector{0.6, 0, 0, 0, 0, 0});
  CHECK(p[11].id == "happy+sad");
  CHECK(p[15].id == "happy+surprised");
  CHECK(p[15].emotion == EmotionVector{1, 0, 0, 0, 1, 0});
}

TEST_CASE("documents: annotation and autosave names, file kinds") {
  CHECK(annotation_path_for("/a/b/face.png") == fs::path("/a/b/face.fcp.json"));
  CHECK(autosave_path_for("/a/b/face.fcp.json") == fs::path("/a/b/face.fcp.autosave.json"));
  const fs::path dir = mien::test::temp_dir("gui-kinds");
  write_text(dir / "bad.json", "{ not json");
  write_text(dir / "set.json", R"({"format":"mien-trainingset"})");
  write_text(dir / "other.json", R"({"format":"something"})");
  CHECK(classify_file(dir / "x.JPG") == FileKind::photo);
  CHECK(classify_file(dir / "x.tem") == FileKind::point_file);
  CHECK(classify_file(dir / "x.txt") == FileKind::unknown);
  CHECK(classify_file(dir / "set.json") == FileKind::training_set);
  CHECK_THROWS_AS(classify_file(dir / "bad.json"), FileError);
  CHECK_THROWS_AS(classify_file(dir / "other.json"), FileError);
  CHECK(is_bundled(mien::test::assets() / "faces" / "astronaut.png"));
  CHECK_FALSE(is_bundled(dir / "face.png"));
}

TEST_CASE("a face saved beside its photo loads back, and a newer autosave is found") {
  const fs::path dir = mien::test::temp_dir("gui-face");
  save_png(dir / "face.png", Image(40, 30, 3, 128));
  LoadedFace fresh = load_face_from_photo(dir / "face.png", Schema::fcp30());
  CHECK(fresh.points.empty());
  CHECK(fresh.doc.annotation_path == dir / "face.fcp.json");
  CHECK(fresh.autosave.empty());

  const Shape points = {{1.5, 2.25}, {10.0, 20.5}, {39.0, 29.0}};
  save_face_annotation(dir / "face.fcp.json", dir / "face.png", points);
  LoadedFace saved = load_face_from_photo(dir / "face.png", Schema::fcp30());
  CHECK(saved.points == points);
  CHECK(saved.doc.saved_points == points);
  LoadedFace via_annotation = load_face_from_annotation(dir / "face.fcp.json", Schema::fcp30());
  CHECK(via_annotation.doc.image_path == dir / "face.png");
  CHECK(via_annotation.points == points);

  save_face_annotation(autosave_path_for(dir / "face.fcp.json"), dir / "face.png", Shape{{5, 5}});
  fs::last_write_time(dir / "face.fcp.json", fs::last_write_time(dir / "face.fcp.json") - std::chrono::seconds(10));
  LoadedFace with_autosave = load_face_from_photo(dir / "face.png", Schema::fcp30());
  CHECK(with_autosave.autosave == dir / "face.fcp.autosave.json");
  CHECK(import_points(with_autosave.autosave, Schema::fcp30()) == Shape{{5, 5}});

  write_text(dir / "broken.png", "not a png");
  CHECK_THROWS_AS(load_face_from_photo(dir / "broken.png", Schema::fcp30()), FileError);
}

TEST_CASE("RecentFiles: newest first, no duplicates, persisted, a broken list starts empty") {
  const fs::path dir = mien::test::temp_dir("gui-recent");
  const fs::path file = dir / "mien" / "recent.json";
  {
    RecentFiles r(file);
    CHECK(r.entries().empty());
    CHECK(r.add(dir / "a.png").empty());
    CHECK(r.add(dir / "b.png").empty());
    CHECK(r.add(dir / "a.png").empty());
    CHECK(r.entries() == std::vector<std::string>{(dir / "a.png").string(), (dir / "b.png").string()});
  }
  CHECK(RecentFiles(file).entries().size() == 2);
  write_text(file, "{ broken");
  CHECK(RecentFiles(file).entries().empty());
}
