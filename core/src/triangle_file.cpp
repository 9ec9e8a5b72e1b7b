// Triangle lists as text: one "i j k" line per triangle (0-based vertex indices),
// '#' starts a comment, blank lines are ignored.

#include <charconv>
#include <string>
#include <string_view>

#include "mien/error.h"
#include "mien/mesh.h"
#include "mien/paths.h"

namespace mien {
namespace {

std::string_view strip_comment_and_space(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  const char* ws = " \t\r";
  const auto b = line.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  return line.substr(b, line.find_last_not_of(ws) - b + 1);
}

}  // namespace

std::vector<Triangle> read_triangles(const std::string& path, std::size_t vertex_count) {
  return parse_triangles(read_file(path), path, vertex_count);
}

std::vector<Triangle> parse_triangles(const std::string& text, const std::string& path, std::size_t vertex_count) {
  std::vector<Triangle> triangles;
  std::size_t start = 0;
  for (int line_number = 1; start < text.size(); ++line_number) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = strip_comment_and_space(std::string_view(text).substr(start, end - start));
    start = end + 1;
    if (line.empty()) continue;

    const std::string where = "line " + std::to_string(line_number) + ": ";
    Triangle t{};
    const char* p = line.data();
    const char* const last = line.data() + line.size();
    int count = 0;
    while (p < last) {
      while (p < last && (*p == ' ' || *p == '\t')) ++p;
      if (p == last) break;
      long long value = 0;
      const auto [next, ec] = std::from_chars(p, last, value);
      if (ec != std::errc() || (next < last && *next != ' ' && *next != '\t'))
        throw FileError(path, where + "expected three vertex indices \"i j k\", got \"" + std::string(line) + "\"");
      if (count == 3)
        throw FileError(path, where + "more than three indices in \"" + std::string(line) + "\"");
      if (value < 0 || static_cast<unsigned long long>(value) >= vertex_count)
        throw FileError(path, where + "vertex index " + std::to_string(value) + " is out of range (the mesh has " +
                                  std::to_string(vertex_count) + " vertices)");
      t[count++] = static_cast<int>(value);
      p = next;
    }
    if (count != 3)
      throw FileError(path, where + "expected three vertex indices \"i j k\", got \"" + std::string(line) + "\"");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw FileError(path, where + "a triangle needs three different vertices, got \"" + std::string(line) + "\"");
    triangles.push_back(t);
  }
  if (triangles.empty()) throw FileError(path, "no triangles in the file");
  return triangles;
}

}  // namespace mien
