#pragma once
// The bundled defaults every front end opens when the user names nothing: paths
// relative to the asset directory (paths.h asset_path).

namespace mien {

/// The default neutral face photo and its 30 FCPs.
inline constexpr const char* kDefaultFace = "faces/astronaut.png";
inline constexpr const char* kDefaultFacePoints = "faces/astronaut.fcp.json";
/// The default expression model and the training set it was made from.
inline constexpr const char* kDefaultModel = "models/additive.json";
inline constexpr const char* kDefaultTrainingSet = "training/default.json";

}  // namespace mien
