// Outputs that cannot hurt inputs (paths.h): replacing a file keeps its mode and writes
// through a symlink, stale temporaries of dead writers are removed, an
// OutputTransaction makes several outputs all or nothing, and same_file /
// refuse_outputs_over_inputs see through symlinks and hard links.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "mien/error.h"
#include "mien/paths.h"
#include "test_common.h"

namespace fs = std::filesystem;

namespace {

using mien::test::write_text;

mode_t mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

/// A PID that is certainly not running: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

}  // namespace

TEST_CASE("output safety: replacing a 0600 file keeps 0600") {
  const auto dir = mien::test::temp_dir("safety-mode");
  const fs::path f = dir / "private.json";
  write_text(f, "old");
  REQUIRE(::chmod(f.c_str(), 0600) == 0);
  mien::write_file_atomically(f, "new");
  CHECK(mien::read_file(f) == "new");
  CHECK(mode_of(f) == 0600);
  // Control: a 0640 file stays 0640 (the mode is copied, not fixed at 0600).
  REQUIRE(::chmod(f.c_str(), 0640) == 0);
  mien::write_file_atomically(f, "newer");
  CHECK(mode_of(f) == 0640);
}

TEST_CASE("output safety: a symlink is written through and stays a symlink") {
  const auto dir = mien::test::temp_dir("safety-symlink");
  fs::create_directories(dir / "real");
  const fs::path target = dir / "real" / "out.png";
  write_text(target, "old");
  const fs::path link = dir / "link.png";
  fs::create_symlink(fs::path("real") / "out.png", link);  // relative, as users make them
  mien::write_file_atomically(link, "new");
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(fs::read_symlink(link) == fs::path("real") / "out.png");
  CHECK(mien::read_file(target) == "new");
  // A dangling link creates its target.
  const fs::path dangling = dir / "dangling.json";
  fs::create_symlink(dir / "real" / "new.json", dangling);
  mien::write_file_atomically(dangling, "created");
  CHECK(fs::is_symlink(fs::symlink_status(dangling)));
  CHECK(mien::read_file(dir / "real" / "new.json") == "created");
  // The temporaries went into the target's folder and are gone.
  for (const auto& e : fs::directory_iterator(dir / "real"))
    CHECK_MESSAGE(e.path().filename().string().find(".tmp-") == std::string::npos, e.path());
}

TEST_CASE("output safety: temporaries of dead writers are removed on the next write to the folder") {
  const auto dir = mien::test::temp_dir("safety-stale");
  const pid_t dead = dead_pid();
  const fs::path stale = dir / (".out.png.tmp-" + std::to_string(dead) + "-0");
  const fs::path alive = dir / (".out.png.tmp-" + std::to_string(::getppid()) + "-3");  // a running process
  const fs::path lookalike = dir / ".notes.tmp-abc-1";                                // not one of ours
  write_text(stale, "half a PNG");
  write_text(alive, "being written");
  write_text(lookalike, "user file");
  mien::write_file_atomically(dir / "other.json", "x");
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(alive));
  CHECK(fs::exists(lookalike));
}

TEST_CASE("output safety: an OutputTransaction that is not committed changes nothing") {
  const auto dir = mien::test::temp_dir("safety-transaction");
  const fs::path a = dir / "a.json", b = dir / "b.png";
  write_text(a, "old a");
  {
    mien::OutputTransaction tx;
    mien::write_file_atomically(a, "new a");
    CHECK(mien::read_file(a) == "old a");  // deferred until commit
    // The second output fails (its folder does not exist): the run gives up.
    CHECK_THROWS_AS(mien::write_file_atomically(dir / "missing" / "b.png", "b"), mien::FileError);
  }
  CHECK(mien::read_file(a) == "old a");
  CHECK_FALSE(fs::exists(b));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 1);  // a.json only: no temporary left

  // Committed: both land.
  {
    mien::OutputTransaction tx;
    mien::write_file_atomically(a, "new a");
    mien::write_file_atomically(b, "new b");
    tx.commit();
  }
  CHECK(mien::read_file(a) == "new a");
  CHECK(mien::read_file(b) == "new b");
  // After the transaction, writes are immediate again.
  mien::write_file_atomically(a, "later");
  CHECK(mien::read_file(a) == "later");
}

TEST_CASE("output safety: same_file sees through symlinks, hard links and '..'") {
  const auto dir = mien::test::temp_dir("safety-same");
  fs::create_directories(dir / "sub");
  const fs::path f = dir / "face.png";
  write_text(f, "pixels");
  fs::create_symlink(f, dir / "sym.png");
  fs::create_hard_link(f, dir / "hard.png");
  CHECK(mien::same_file(f, dir / "sym.png"));
  CHECK(mien::same_file(f, dir / "hard.png"));
  CHECK(mien::same_file(f, dir / "sub" / ".." / "face.png"));
  write_text(dir / "copy.png", "pixels");
  CHECK_FALSE(mien::same_file(f, dir / "copy.png"));  // equal bytes, another file
  // Not yet existing: compared by resolved folder and name.
  fs::create_directory_symlink(dir / "sub", dir / "sublink");
  CHECK(mien::same_file(dir / "sub" / "new.json", dir / "sublink" / "new.json"));
  CHECK_FALSE(mien::same_file(dir / "sub" / "new.json", dir / "sub" / "other.json"));

  CHECK_THROWS_WITH_AS(mien::refuse_outputs_over_inputs({{"--output", dir / "hard.png"}}, {{"--face", f}}),
                       doctest::Contains("is the same file as --face"), mien::UsageError);
  CHECK_THROWS_WITH_AS(mien::refuse_outputs_over_inputs({{"--output", dir / "n.png"}, {"--points-out", dir / "n.png"}}, {}),
                       doctest::Contains("two outputs cannot share a file"), mien::UsageError);
  CHECK_NOTHROW(mien::refuse_outputs_over_inputs({{"--output", dir / "copy.png"}, {"--points-out", ""}},
                                                 {{"--face", f}, {"--model", ""}}));
}
