#pragma once
// Errors that come from files and users (as opposed to programmer errors, which are
// asserts). Every message names where it comes from and what was expected, e.g.
//   "faces/a.json: point 12 has a NaN coordinate"
// The CLI catches mien::Error at the top and exits 1; the app shows the message.

#include <stdexcept>
#include <string>

namespace mien {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be read, parsed or validated. what() = "<path>: <problem>".
class FileError : public Error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The data make a computation impossible (singular system, duplicate inputs,
/// degenerate face frame, ...). what() says which data and why.
class DataError : public Error {
 public:
  using Error::Error;
};

/// A request is malformed: an option, a slider value or a name that is not one of the
/// valid ones. Front ends treat it as bad usage (the CLI exits 2, the app shows it).
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace mien
