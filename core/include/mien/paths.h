#pragma once
// Where mien finds its bundled files. Order: the MIEN_ASSETS environment variable,
// then the source tree's assets/ (compiled in), then ../share/mien/assets next to the
// executable. Throws FileError naming every place tried when none exists.

#include <filesystem>
#include <string>
#include <vector>

namespace mien {

std::filesystem::path asset_dir();

/// asset_dir() / relative, without checking that the file exists.
std::filesystem::path asset_path(const std::string& relative);

/// The bundled real-face sets (data/london, data/lisa: CC BY 4.0, see their
/// ATTRIBUTION.md). Order: the MIEN_DATA environment variable, then the source tree's
/// data/ (compiled in), then ../share/mien/data next to the executable. Returns the
/// first that exists, else the compiled-in path (callers name it in their message).
std::filesystem::path data_dir();

/// "0.1.0"
const char* version_string();

/// Writes `contents` to `target` atomically: a temporary file beside it, flushed, then
/// renamed over the target. On any failure the temporary is removed, the previous
/// target is left untouched, and FileError(target, reason) is thrown.
/// Replacing keeps what the user set up: a symlink is written through (its target is
/// replaced, the link stays), and the file's permission bits (and owner, where
/// allowed) carry over. A hard link is not kept: the rename gives the name a new
/// inode, which is what makes the write atomic. Temporaries left in the folder by a
/// killed writer (".NAME.tmp-PID-N" whose PID is no longer running) are removed first.
/// Inside an OutputTransaction the rename waits for commit().
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

/// Makes a run's outputs all or nothing. While one is alive on this thread,
/// write_file_atomically writes each output's complete temporary but defers the rename;
/// commit() renames them all; destruction without commit() removes the temporaries.
/// So a command that fails after writing its first output leaves every existing file
/// as it was and creates none (`synth --points-out a.json -o /nonexistent/o.png`).
/// Not nestable: a second one on the same thread is a programming error (asserted).
class OutputTransaction {
 public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  /// Renames every staged temporary over its target, in the order written. FileError
  /// naming the target if a rename fails (the temporaries not yet renamed are removed).
  void commit();

  struct Staged {
    std::filesystem::path temp, target;
  };
  /// Called by write_file_atomically.
  void stage(Staged s) { staged_.push_back(std::move(s)); }

 private:
  std::vector<Staged> staged_;
};

/// An option's name and the path given to it, for the output-over-input check.
struct NamedPath {
  std::string what;  ///< "--fcp", "the training set", ...
  std::filesystem::path path;
};

/// True when `a` and `b` name one file: for existing files the same device and inode
/// (so symlinks and hard links count), otherwise the same resolved folder and name.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// UsageError when an output would replace one of the inputs, or two outputs are the
/// same file: "--points-out a.json is the same file as --fcp a.json; ...". Checked by
/// every command before any work, so no input can be overwritten by its own output.
void refuse_outputs_over_inputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

/// Reads a whole file; FileError when it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

}  // namespace mien
