#pragma once
// Slider presets for the cases of the paper's Figure 2: (a) each emotion at full
// strength, (b) the five degrees of happy RBN1 was trained on (1.0 .. 0.6), (c, d)
// the mixtures shown for RBN2, each pair at (1, 1).

#include <string>
#include <vector>

#include "mien/types.h"

namespace mien::gui {

struct Preset {
  std::string id;       ///< command suffix: "happy", "happy-0.8", "happy+sad"
  std::string label;
  EmotionVector emotion{};
};

const std::vector<Preset>& figure2_presets();

}  // namespace mien::gui
