#pragma once
// A private config folder for the headless App tests, so the recent-files list and the
// settings of the user running them are never touched.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_common.h"

namespace mien::test {

struct IsolatedConfig {
  explicit IsolatedConfig(const std::string& tag = "app-config") : dir(temp_dir(tag)) {
    ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  }
  std::filesystem::path dir;
};

}  // namespace mien::test
