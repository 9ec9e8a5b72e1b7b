#pragma once
// Basic value types shared by every part of mien.
//
// Coordinates: unless a name says otherwise, a point is in *image pixels*: x right,
// y down, pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5)
// (OpenGL's convention; docs/design-notes.md, "Conventions that decide correctness"). Face-normalized coordinates (units of
// `base`, y up along the face) only appear through FaceFrame and say so in their names.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/geometric.hpp>  // dot, length, distance, normalize for Vec2
#include <glm/vec2.hpp>

namespace mien {

using Vec2 = glm::dvec2;

/// A set of landmarks in image pixels, in schema order (for FCP30: 30 points).
using Shape = std::vector<Vec2>;

/// The six universal expressions, in the paper's order. Binding for every file.
inline constexpr std::size_t kEmotionCount = 6;
using EmotionVector = std::array<double, kEmotionCount>;
inline constexpr std::array<std::string_view, kEmotionCount> kEmotionNames = {
    "happy", "sad", "angry", "fear", "surprised", "disgusted"};

/// Index of an emotion name, or -1 when it is not one of kEmotionNames.
int emotion_index(std::string_view name);

/// "happy=0.8,sad=0.2" style text for messages and file provenance.
std::string format_emotion(const EmotionVector& e);

}  // namespace mien
