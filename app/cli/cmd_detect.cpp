// mien detect: automatic FCPs (dlib's 68-point predictor mapped through the schema).
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/auto_place.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "cli/json_output.h"
#include "mien/paths.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"

namespace mien::cli {

int cmd_detect(const Args& args) {
  ArgParser p("detect", "Find the face in a photo and place its 30 FCPs automatically (dlib).");
  p.positionals("IMG", 1, 1, "face photo, PNG or JPEG")
      .option("output", "ANN", "annotation to write (.json, .pts or .tem); .pts/.tem with --ibug68 keep all 68 points "
                               "(optional with --json, which prints the points)", "o")
      .flag("ibug68", "write dlib's 68 iBUG points instead of the 30 FCPs (.pts or .tem only)");
  add_face_index_option(p);
  add_json_flag(p);
  p.epilog("A photo with several faces is refused unless --face-index picks one (0 = the largest).");
  if (!p.parse(args)) return 0;
  const std::string image_path = p.positional()[0];
  const bool json = p.has("json");
  const std::optional<std::string> out_arg = json ? p.value("output") : std::optional<std::string>(p.required("output"));
  if (out_arg) {
    require_point_extension(*out_arg, "--output");
    refuse_outputs_over_inputs({{"--output", *out_arg}}, {{"the photo", image_path}});
    if (p.has("ibug68") && std::filesystem::path(*out_arg).extension() == ".json")
      throw UsageError("--ibug68: a .json annotation holds the 30 FCPs; use .pts");
  }
  const Image image = load_image(image_path, 3);
  const AutoPlacement face = place_fcps(image, image_path, face_index_option(p));
  if (out_arg) {
    const std::filesystem::path out = *out_arg;
    if (p.has("ibug68")) write_point_file(out, face.ibug68);
    else if (out.extension() == ".json") write_annotation(out, Annotation{face.fcp30, std::filesystem::absolute(image_path)});
    else write_point_file(out, face.fcp30);
  }
  if (json) {
    Json doc{{"command", "detect"}, {"image", image_path}, {"width", image.width}, {"height", image.height}};
    doc["output"] = out_arg ? Json(*out_arg) : Json(nullptr);
    doc["placement"] = placement_json(face);
    doc["fcp30"] = points_json(face.fcp30);
    doc["ibug68"] = points_json(face.ibug68);
    print_json(doc);
    return 0;
  }
  std::printf("wrote %s (%d face(s) found, face %d; face box %.0f,%.0f-%.0f,%.0f, confidence %.2f)\n",
              out_arg->c_str(), face.faces_found, face.face_index, face.left, face.top, face.right, face.bottom,
              face.score);
  return 0;
}

}  // namespace mien::cli
