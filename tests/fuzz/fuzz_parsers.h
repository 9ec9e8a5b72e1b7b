#pragma once
// The parsers mien exposes to files a user may be handed, one fuzz entry per parser.
// Shared by the libFuzzer targets (MIEN_FUZZ=ON, clang) and the replay driver that
// CTest runs on every build (tests/fuzz/crashes and the seed corpora).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mien::fuzz {

/// Names of the parsers, as used for target names (fuzz_<name>) and corpus folders.
const std::vector<std::string>& parser_names();

/// Feeds `data` to the parser `name` through its file-level entry point (the bytes are
/// written to a file with the parser's extension, then loaded, as a user's file would
/// be). Errors the parser reports (mien::Error) are the expected outcome for bad input;
/// anything else (a crash, a sanitizer report, another exception) is a finding.
/// Returns false for an unknown name.
bool run_parser(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace mien::fuzz
