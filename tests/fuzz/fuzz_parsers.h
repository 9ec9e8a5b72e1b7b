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

/// Feeds `data` to the parser `name` through its in-memory entry point (parse_annotation,
/// parse_point_file, parse_training_set, parse_model, parse_triangles, decode_image,
/// Schema::parse): the functions the file readers call after reading the file, so the
/// fuzzed code is the code a user's file reaches, without a file per input. Errors the parser reports (mien::Error) are the expected outcome for bad input;
/// anything else (a crash, a sanitizer report, another exception) is a finding.
/// Returns false for an unknown name.
bool run_parser(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace mien::fuzz
