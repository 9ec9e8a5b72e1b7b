// Asset lookup, atomic writes, whole-file reads, and the small helpers of types.h.
#include <cstdlib>
#include <fstream>

#include "mien/error.h"
#include "mien/paths.h"
#include "mien/types.h"
#include "test_common.h"

namespace fs = std::filesystem;

namespace {

/// Sets an environment variable for one scope and restores the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("paths: asset_dir honours MIEN_ASSETS and falls back to the source tree") {
  const auto dir = mien::test::temp_dir("paths-assets");
  std::ofstream(dir / "fcp30.json") << "{}";
  {
    ScopedEnv env("MIEN_ASSETS", dir.string());
    CHECK(mien::asset_dir() == dir);
    CHECK(mien::asset_path("models/rbn1.json") == dir / "models" / "rbn1.json");
  }
  {
    // A directory without the schema is not an asset directory: the compiled-in one wins.
    ScopedEnv env("MIEN_ASSETS", (dir / "nothing-here").string());
    CHECK(fs::equivalent(mien::asset_dir(), mien::test::assets()));
  }
  CHECK(fs::is_regular_file(mien::asset_path("fcp30.json")));
}

TEST_CASE("paths: version string is the project version") {
  CHECK(std::string(mien::version_string()) == "0.1.0");
}

TEST_CASE("paths: write_file_atomically replaces the file and leaves no temporaries") {
  const auto dir = mien::test::temp_dir("paths-atomic");
  mien::write_file_atomically(dir / "a.txt", "first");
  CHECK(mien::read_file(dir / "a.txt") == "first");
  mien::write_file_atomically(dir / "a.txt", std::string("second\0with nul", 15));
  CHECK(mien::read_file(dir / "a.txt") == std::string("second\0with nul", 15));
  mien::write_file_atomically(dir / "empty.txt", "");
  CHECK(mien::read_file(dir / "empty.txt").empty());

  // Failing writes: no directory; the target is a non-empty directory (rename fails).
  CHECK_THROWS_WITH_AS(mien::write_file_atomically(dir / "missing" / "b.txt", "x"),
                       doctest::Contains("b.txt: cannot create temporary file"), mien::FileError);
  fs::create_directories(dir / "busy" / "child");
  CHECK_THROWS_WITH_AS(mien::write_file_atomically(dir / "busy", "x"), doctest::Contains("busy: cannot rename"),
                       mien::FileError);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 3);  // a.txt, empty.txt, busy
}

TEST_CASE("paths: read_file errors name the path") {
  const auto dir = mien::test::temp_dir("paths-read");
  CHECK_THROWS_WITH_AS(mien::read_file(dir / "nope.txt"), doctest::Contains("nope.txt: cannot open"), mien::FileError);
  CHECK_THROWS_WITH_AS(mien::read_file(dir), doctest::Contains("is a directory"), mien::FileError);
}

TEST_CASE("types: emotion names and formatting") {
  CHECK(mien::emotion_index("happy") == 0);
  CHECK(mien::emotion_index("disgusted") == 5);
  CHECK(mien::emotion_index("surprise") == -1);
  CHECK(mien::emotion_index("") == -1);
  CHECK(mien::format_emotion({0.8, 0.2, 0, 0, 0, 0}) == "happy=0.8,sad=0.2");
  CHECK(mien::format_emotion({0, 0, 0, 0, 0, 1}) == "disgusted=1");
  CHECK(mien::format_emotion({}) == "neutral");
}
