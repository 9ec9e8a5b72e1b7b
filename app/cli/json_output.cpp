#include "cli/json_output.h"

#include <cstdio>

#include "cli/args.h"

namespace mien::cli {

void add_json_flag(ArgParser& parser) {
  parser.flag("json", "print the result as one JSON document on stdout (for scripts); messages stay on stderr");
}

Json emotion_json(const EmotionVector& emotion) {
  Json out = Json::object();
  for (std::size_t i = 0; i < kEmotionCount; ++i) out[std::string(kEmotionNames[i])] = emotion[i];
  return out;
}

Json points_json(const Shape& points) {
  Json out = Json::array();
  for (const auto& p : points) out.push_back({p.x, p.y});
  return out;
}

Json placement_json(const AutoPlacement& p) {
  return Json{{"source", "dlib"},
              {"face_index", p.face_index},
              {"faces_found", p.faces_found},
              {"box", {p.left, p.top, p.right, p.bottom}},
              {"confidence", p.score}};
}

void print_json(const Json& document) {
  // Non-finite numbers would print as null silently; nothing here produces them, and
  // a script reading null gets a clear type error rather than a wrong number.
  std::printf("%s\n", document.dump(2).c_str());
  std::fflush(stdout);
}

}  // namespace mien::cli
