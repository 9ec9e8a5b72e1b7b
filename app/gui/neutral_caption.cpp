#include "gui/neutral_caption.h"

#include <array>
#include <cctype>
#include <string_view>
#include <vector>

namespace mien::gui {
namespace {

/// The file name's words, lower case: "013_Smile-2.jpg" -> 013, smile, 2.
std::vector<std::string> name_words(const std::filesystem::path& photo) {
  std::vector<std::string> words(1);
  for (char c : photo.stem().string()) {
    if (std::isalnum(static_cast<unsigned char>(c))) words.back().push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    else if (!words.back().empty()) words.emplace_back();
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

/// Word stems that name an expression (a stem matches a word that starts with it).
constexpr std::array<std::string_view, 12> kExpressionStems = {"smil", "happ", "laugh", "sad", "angr", "anger",
                                                              "fear", "afraid", "surpris", "disgust", "expressive", "grin"};

}  // namespace

NeutralCaption neutral_caption(const std::filesystem::path& photo, bool known_neutral) {
  if (known_neutral) return {"neutral", false};
  const std::vector<std::string> words = name_words(photo);
  for (const std::string& w : words)
    if (w == "neutral") return {"neutral", false};
  for (const std::string& w : words)
    for (std::string_view stem : kExpressionStems)
      if (w.rfind(stem, 0) == 0)
        return {"'" + w + "' photo, warped as if neutral: the sliders add to what it shows", true};
  return {"photo, taken as neutral", false};
}

}  // namespace mien::gui
