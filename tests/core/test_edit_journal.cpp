// The app's edit journal (edit_journal.h): replay, torn tails, compaction.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mien/edit_journal.h"
#include "mien/error.h"
#include "mien/paths.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("mien-journal-test-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter()++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Points with coordinates that do not print exactly in a few digits.
mien::Shape clicks(std::size_t n) {
  mien::Shape s;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    s.emplace_back(100.0 / 3.0 + 17.1 * k, 0.1 + 1.0 / (k + 7.0));
  }
  return s;
}

}  // namespace

TEST_CASE("edit journal: 12 placed points replay bit for bit after the process is gone") {
  TempDir dir;
  const fs::path j = dir.path / "face.fcp.journal";
  const mien::Shape all = clicks(12);
  {
    mien::EditJournal journal = mien::EditJournal::create(j, {});
    mien::Shape placed;
    for (const mien::Vec2& p : all) {
      placed.push_back(p);
      CHECK(journal.record(placed));
    }
    CHECK_FALSE(journal.record(placed));  // nothing changed: nothing written
    CHECK(journal.edits() == 12);
    // No close, no flush call: every record was fdatasync'd when recorded. (The object
    // is destroyed here, which only closes the descriptor.)
  }
  const auto r = mien::replay_journal(j);
  REQUIRE(r);
  CHECK(r->base.empty());
  CHECK(r->edits == 12);
  CHECK_FALSE(r->torn_tail);
  REQUIRE(r->points.size() == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    CHECK(r->points[i].x == all[i].x);  // exact: shortest round-trip numbers
    CHECK(r->points[i].y == all[i].y);
  }
  CHECK(r->good_bytes == fs::file_size(j));
  // One line per record: header, base, 12 edits.
  const std::string text = slurp(j);
  CHECK(std::count(text.begin(), text.end(), '\n') == 14);
  CHECK(text.rfind("mien-journal 1\n", 0) == 0);
}

TEST_CASE("edit journal: moves, removals and an unchanged state") {
  TempDir dir;
  const fs::path j = dir.path / "a.journal";
  mien::Shape s = clicks(5);
  mien::EditJournal journal = mien::EditJournal::create(j, s);
  s[2] = {1.5, -2.25};
  CHECK(journal.record(s));
  s.pop_back();
  s.pop_back();
  CHECK(journal.record(s));  // a count-only edit (undoing two placements)
  s.push_back({9.0, 9.0});
  CHECK(journal.record(s));
  const auto r = mien::replay_journal(j);
  REQUIRE(r);
  CHECK(r->base == clicks(5));
  CHECK(r->points == s);
  CHECK(r->edits == 3);
  // Only the changed point is written for a move.
  const std::string text = slurp(j);
  CHECK(text.find(" edit 5 2:1.5,-2.25\n") != std::string::npos);
  CHECK(text.find(" edit 3\n") != std::string::npos);
}

TEST_CASE("edit journal: a torn or damaged last record is ignored, and the journal resumes before it") {
  TempDir dir;
  const fs::path j = dir.path / "t.journal";
  mien::Shape s;
  {
    mien::EditJournal journal = mien::EditJournal::create(j, {});
    for (const mien::Vec2& p : clicks(4)) {
      s.push_back(p);
      journal.record(s);
    }
  }
  const std::string whole = slurp(j);
  const std::size_t last_line = whole.rfind('\n', whole.size() - 2) + 1;  // start of the 4th edit
  SUBCASE("cut in the middle of the last record (killed during the write)") {
    for (std::size_t cut = last_line + 1; cut < whole.size(); cut += 7) {
      spit(j, whole.substr(0, cut));
      const auto r = mien::replay_journal(j);
      REQUIRE(r);
      CHECK(r->torn_tail);
      CHECK(r->edits == 3);
      CHECK(r->points == mien::Shape(s.begin(), s.begin() + 3));
      CHECK(r->good_bytes == last_line);
    }
  }
  SUBCASE("a flipped byte in the last record (checksum)") {
    std::string bad = whole;
    bad[bad.size() - 3] = bad[bad.size() - 3] == '1' ? '2' : '1';
    spit(j, bad);
    const auto r = mien::replay_journal(j);
    REQUIRE(r);
    CHECK(r->torn_tail);
    CHECK(r->edits == 3);
  }
  SUBCASE("a wrong length with a matching-looking line") {
    std::string bad = whole.substr(0, last_line) + "5 00000000 edit 4\n";
    spit(j, bad);
    const auto r = mien::replay_journal(j);
    REQUIRE(r);
    CHECK(r->torn_tail);
    CHECK(r->edits == 3);
  }
  SUBCASE("resuming cuts the torn end off and appends after the last good record") {
    spit(j, whole.substr(0, whole.size() - 5));
    const auto r = mien::replay_journal(j);
    REQUIRE(r);
    mien::EditJournal journal = mien::EditJournal::resume(j, *r);
    CHECK(fs::file_size(j) == last_line);
    mien::Shape next = r->points;
    next.push_back({7.0, 8.0});
    CHECK(journal.record(next));
    const auto again = mien::replay_journal(j);
    REQUIRE(again);
    CHECK_FALSE(again->torn_tail);
    CHECK(again->edits == 4);
    CHECK(again->points == next);
  }
  SUBCASE("a header cut short: nothing to replay, not an error") {
    spit(j, "mien-jour");
    const auto r = mien::replay_journal(j);
    REQUIRE(r);
    CHECK(r->torn_tail);
    CHECK(r->points.empty());
    CHECK(r->edits == 0);
  }
}

TEST_CASE("edit journal: compaction leaves one base record with the same state") {
  TempDir dir;
  const fs::path j = dir.path / "c.journal";
  mien::EditJournal journal = mien::EditJournal::create(j, {});
  mien::Shape s;
  for (int round = 0; round < 20; ++round)
    for (const mien::Vec2& p : clicks(10)) {
      s.push_back(p + mien::Vec2(round, 0.0));
      if (s.size() > 10) s.erase(s.begin());
      journal.record(s);
    }
  const auto before = fs::file_size(j);
  journal.compact(s);
  CHECK(fs::file_size(j) < before / 10);
  auto r = mien::replay_journal(j);
  REQUIRE(r);
  CHECK(r->edits == 0);
  CHECK(r->base == s);
  CHECK(r->points == s);
  // It goes on appending after a compaction.
  s[0] = {1.0, 1.0};
  CHECK(journal.record(s));
  r = mien::replay_journal(j);
  REQUIRE(r);
  CHECK(r->edits == 1);
  CHECK(r->points == s);
}

TEST_CASE("edit journal: it compacts itself after kCompactAfterEdits edits") {
  TempDir dir;
  const fs::path j = dir.path / "auto.journal";
  mien::EditJournal journal = mien::EditJournal::create(j, clicks(3));
  mien::Shape s = clicks(3);
  for (std::size_t k = 0; k < mien::EditJournal::kCompactAfterEdits + 5; ++k) {
    s[k % 3].x += 0.25;
    REQUIRE(journal.record(s));
  }
  CHECK(journal.edits() < 10);
  const auto r = mien::replay_journal(j);
  REQUIRE(r);
  CHECK(r->points == s);
  CHECK(r->edits == journal.edits());
}

TEST_CASE("edit journal: a file that is not a journal is refused naming the file, no file is nullopt") {
  TempDir dir;
  CHECK_FALSE(mien::replay_journal(dir.path / "none.journal"));
  const fs::path other = dir.path / "x.journal";
  spit(other, "{\"format\": \"mien-annotation\"}\n");
  try {
    (void)mien::replay_journal(other);
    FAIL("accepted a JSON file as a journal");
  } catch (const mien::FileError& e) {
    CHECK(std::string(e.what()).find(other.string()) != std::string::npos);
    CHECK(std::string(e.what()).find("not a mien edit journal") != std::string::npos);
  }
  // A base record that is not one (checksummed but nonsense): treated as damaged.
  spit(other, "mien-journal 1\n");
  auto r = mien::replay_journal(other);
  REQUIRE(r);
  CHECK(r->points.empty());
  CHECK_FALSE(r->torn_tail);
}

TEST_CASE("edit journal: beside the annotation, and a write failure names the file") {
  CHECK(mien::journal_path_for("/photos/face.fcp.json") == fs::path("/photos/face.fcp.journal"));
  CHECK_THROWS_WITH_AS(mien::EditJournal::create("/nonexistent-folder/x.journal", {}),
                       doctest::Contains("/nonexistent-folder/x.journal"), mien::FileError);
}
