// Replays inputs through the fuzzed parsers without libFuzzer, with any compiler:
//   mien_fuzz_replay DIR...   every file under DIR/<parser>/ goes to <parser>
//   mien_fuzz_replay --parser NAME FILE...
// CTest runs it on tests/fuzz/crashes (every input that ever crashed mien) and on the
// seed corpora, so a crash found once stays fixed. Exit 0 when every input was handled
// (accepted or refused with a mien::Error); a crash ends the process, which CTest
// reports with the file name printed just before it.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_parsers.h"

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool replay(const std::string& parser, const fs::path& file) {
  const std::string bytes = read_bytes(file);
  std::printf("%s <- %s (%zu bytes)\n", parser.c_str(), file.string().c_str(), bytes.size());
  std::fflush(stdout);
  if (!mien::fuzz::run_parser(parser, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) {
    std::fprintf(stderr, "unknown parser '%s'\n", parser.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "--parser") == 0) {
    for (int i = 3; i < argc; ++i)
      if (!replay(argv[2], argv[i])) return 2;
    return 0;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: mien_fuzz_replay DIR... | --parser NAME FILE...\n");
    return 2;
  }
  std::size_t count = 0;
  for (int i = 1; i < argc; ++i) {
    const fs::path root = argv[i];
    if (!fs::is_directory(root)) {
      std::fprintf(stderr, "not a directory: %s\n", root.c_str());
      return 2;
    }
    for (const std::string& parser : mien::fuzz::parser_names()) {
      if (!fs::is_directory(root / parser)) continue;
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(root / parser))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        if (!replay(parser, f)) return 2;
        ++count;
      }
    }
    for (const auto& e : fs::directory_iterator(root))
      if (e.is_directory() &&
          std::find(mien::fuzz::parser_names().begin(), mien::fuzz::parser_names().end(), e.path().filename()) ==
              mien::fuzz::parser_names().end()) {
        std::fprintf(stderr, "%s: not a parser name (a typo would silently skip its inputs)\n", e.path().c_str());
        return 2;
      }
  }
  std::printf("replayed %zu inputs without a crash\n", count);
  return count > 0 ? 0 : 1;
}
