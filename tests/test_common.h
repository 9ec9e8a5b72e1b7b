#pragma once
// Helpers shared by the test suites.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <cstdlib>
#include <unistd.h>
#include <string>

#include <doctest/doctest.h>

namespace mien::test {

/// The real-face sets: the repository's data/ (MIEN_SHARED_DATA points elsewhere), or
/// nullopt when that folder has no london/ set.
inline std::optional<std::filesystem::path> shared_data() {
  std::filesystem::path p = MIEN_TEST_SHARED_DATA;
  if (const char* env = std::getenv("MIEN_SHARED_DATA")) p = env;
  if (std::filesystem::is_directory(p / "london")) return p;
  return std::nullopt;
}

inline std::filesystem::path assets() { return MIEN_TEST_ASSETS; }
inline std::filesystem::path source_dir() { return MIEN_TEST_SOURCE_DIR; }

/// Writes `text` to `p` byte for byte (binary: no newline translation).
inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// A fresh, empty temporary directory for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("mien-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace mien::test

/// Use at the top of a test that needs data/:
///   auto data = MIEN_REQUIRE_SHARED_DATA();
///   if (!data) return;
/// data/ is part of the repository, so its absence fails the test (naming the folder
/// looked in) instead of skipping it: a skip would hide a broken checkout.
#define MIEN_REQUIRE_SHARED_DATA()                                                                  \
  ([]() {                                                                                           \
    auto d = mien::test::shared_data();                                                             \
    if (!d)                                                                                         \
      FAIL_CHECK("the repository's data/ has no london/ set (looked in "                            \
                 << (std::getenv("MIEN_SHARED_DATA") ? std::getenv("MIEN_SHARED_DATA") : MIEN_TEST_SHARED_DATA) \
                 << "; MIEN_SHARED_DATA overrides it)");                                            \
    return d;                                                                                       \
  }())
