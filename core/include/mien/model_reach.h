#pragma once
// What a model can show: the emotions it moves the face for. A model trained only on
// smiles has a sad slider that does (nearly) nothing, and a user dragging it sees an
// unchanged face with no reason given; the app names such emotions beside the sliders.

#include <vector>

#include "mien/emotion.h"
#include "mien/model.h"

namespace mien {

/// Below this, an emotion at full strength "moves nothing": no FCP moves further than
/// 0.02 base (about 0.6 mm on an adult face) from where the neutral input puts it. Any
/// trained emotion moves some point at least 0.1 base (the weakest London smiles' mouth
/// corners move 0.2; the authored prototypes 0.15 to 0.55).
inline constexpr double kInertEmotionBound = 0.02;

/// Indices (kEmotionNames order) of the emotions that, alone at kEmotionRange.max, move
/// no FCP further than `bound` base units from the all-zero input's displacement.
std::vector<std::size_t> inert_emotions(const ExpressionModel& model, double bound = kInertEmotionBound);

}  // namespace mien
