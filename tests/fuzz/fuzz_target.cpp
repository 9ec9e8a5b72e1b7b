// A libFuzzer target for one parser, chosen at build time (MIEN_FUZZ_PARSER, see
// CMakeLists.txt): fuzz_annotation_json, fuzz_png, ...
#include <cstdint>
#include <cstdlib>
#include <cstdio>

#include "fuzz_parsers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!mien::fuzz::run_parser(MIEN_FUZZ_PARSER, data, size)) {
    std::fprintf(stderr, "unknown parser %s\n", MIEN_FUZZ_PARSER);
    std::abort();
  }
  return 0;
}
