#pragma once
// The bundled defaults every front end opens when the user names nothing: paths
// relative to the asset directory (paths.h asset_path).

namespace mien {

/// The default neutral face photo and its 30 FCPs: a neutral, closed-mouth front photo
/// of the Face Research Lab London Set (CC BY 4.0, faces/ATTRIBUTION.md). The other
/// bundled faces (three more London faces, the astronaut) are extras.
inline constexpr const char* kDefaultFace = "faces/london_011.jpg";
inline constexpr const char* kDefaultFacePoints = "faces/london_011.fcp.json";
/// The default expression model and the training set it was made from.
inline constexpr const char* kDefaultModel = "models/additive.json";
inline constexpr const char* kDefaultTrainingSet = "training/default.json";

}  // namespace mien
