#pragma once
// The decoders' progress reports, recorded and checked the same way by the JPEG, PNG and
// preview tests.
#include <algorithm>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "mien/image.h"

namespace mien::test {

struct RecordedDecode {
  Image image;
  std::vector<double> reports;  ///< every fraction the decoder reported, in order
};

/// decode_image on `bytes` (named `name` in messages), keeping every progress report.
inline RecordedDecode decode_recording_progress(const std::string& bytes, const std::string& name) {
  RecordedDecode r;
  r.image = decode_image(bytes, name, 0, [&](double f) {
    r.reports.push_back(f);
    return true;
  });
  return r;
}

/// At least `at_least` reports, never falling, the first below `first_below`, the last 1.
inline void check_rising_progress(const std::vector<double>& reports, std::size_t at_least, double first_below) {
  REQUIRE(reports.size() >= at_least);
  CHECK(std::is_sorted(reports.begin(), reports.end()));
  CHECK(reports.front() < first_below);
  CHECK(reports.back() == 1.0);
}

}  // namespace mien::test
