// mien detect: automatic FCPs (dlib's 68-point predictor mapped through the schema).
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/cli.h"
#include "detect/landmark_detector.h"
#include "mien/paths.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"

namespace mien::cli {

int cmd_detect(const Args& args) {
  ArgParser p("detect", "Find the face in a photo and place its 30 FCPs automatically (dlib).");
  p.positionals("IMG", 1, 1, "face photo, PNG or JPEG")
      .option("output", "ANN", "annotation to write (.json, .pts or .tem); .pts/.tem with --ibug68 keep all 68 points", "o")
      .flag("ibug68", "write dlib's 68 iBUG points instead of the 30 FCPs (.pts or .tem only)");
  if (!p.parse(args)) return 0;
  const std::string image_path = p.positional()[0];
  const std::filesystem::path out = p.required("output");
  refuse_outputs_over_inputs({{"--output", out}}, {{"the photo", image_path}});
  if (!detect::detection_available())
    throw Error("automatic landmarks are not available in this build (needs libdlib-dev and libdlib-data)");
  const Image image = load_image(image_path, 3);
  const auto faces = detect::detect_faces(image);
  if (faces.empty()) throw FileError(image_path, "no face found");
  const auto& face = faces.front();
  if (p.has("ibug68")) {
    if (out.extension() == ".json") throw UsageError("--ibug68: a .json annotation holds the 30 FCPs; use .pts");
    write_point_file(out, face.ibug68);
  } else if (out.extension() == ".json") {
    write_annotation(out, Annotation{face.fcp30, std::filesystem::absolute(image_path)});
  } else {
    write_point_file(out, face.fcp30);
  }
  std::printf("wrote %s (%zu face(s) found; face box %.0f,%.0f-%.0f,%.0f, confidence %.2f)\n", out.c_str(),
              faces.size(), face.left, face.top, face.right, face.bottom, face.score);
  return 0;
}

}  // namespace mien::cli
