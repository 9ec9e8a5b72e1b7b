#include "gui/presets.h"

#include <cstdio>

namespace mien::gui {
namespace {

std::vector<Preset> make_presets() {
  std::vector<Preset> out;
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    Preset p;
    p.id = std::string(kEmotionNames[i]);
    p.label = "Fig. 2a: " + p.id;
    p.emotion[i] = 1.0;
    out.push_back(p);
  }
  for (int tenths = 10; tenths >= 6; --tenths) {
    Preset p;
    char degree[8];
    std::snprintf(degree, sizeof degree, "%.1f", tenths / 10.0);
    p.id = std::string("happy-") + degree;
    p.label = std::string("Fig. 2b: happy ") + degree;
    p.emotion[0] = tenths / 10.0;
    out.push_back(p);
  }
  const std::pair<int, int> mixes[] = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}};
  for (auto [a, b] : mixes) {
    Preset p;
    p.id = std::string(kEmotionNames[static_cast<std::size_t>(a)]) + "+" + std::string(kEmotionNames[static_cast<std::size_t>(b)]);
    p.label = "Fig. 2c/d: " + p.id;
    p.emotion[static_cast<std::size_t>(a)] = 1.0;
    p.emotion[static_cast<std::size_t>(b)] = 1.0;
    out.push_back(p);
  }
  return out;
}

}  // namespace

const std::vector<Preset>& figure2_presets() {
  static const std::vector<Preset> presets = make_presets();
  return presets;
}

}  // namespace mien::gui
