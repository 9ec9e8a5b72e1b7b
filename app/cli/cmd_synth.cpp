// mien synth: the paper's whole pipeline, from a neutral face and its 30 FCPs to a
// warped PNG: model -> displacements -> de-normalize (eqs. 5-8) -> mesh -> warp.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "cli/json_output.h"
#include "mien/annotation.h"
#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"

namespace mien::cli {

int cmd_synth(const Args& args) {
  ArgParser p("synth", "Synthesize an expression on a neutral face and write the warped photo as PNG.");
  p.option("face", "IMG", "neutral face photo, PNG or JPEG (default: the bundled face)")
      .option("fcp", "ANN", fcp_option_help(".json, .pts (30 or 68 points) or .tem (30 or 189)"))
      .option("model", "MODEL", "model file (default: " + std::string(kDefaultModel) + " in the asset directory)")
      .option("emotion", "E", "slider values, e.g. happy=0.8,sad=0.2 or six numbers (default: all zero = neutral)")
      .option("backend", "cpu|gl", "warp on the CPU (default: exact, no context to create) or on the GPU through OSMesa")
      .option("warp", "triangles|smooth", warp_option_help())
      .flag("no-texture", texture_option_help())
      .option("output", "OUT.png", "the PNG to write", "o")
      .option("points-out", "PTS", "also write the synthesized FCPs in image pixels (.json, .pts or .tem)")
      .epilog("Examples:\n  mien synth --emotion happy=1 -o happy.png\n"
              "  mien synth --face photo.jpg --emotion happy=0.8,sad=0.2 -o out.png   (FCPs saved beside the photo, else dlib)");
  add_face_index_option(p);
  add_json_flag(p);
  if (!p.parse(args)) return 0;
  const std::string out = p.required("output");
  const std::string model_path = p.value_or("model", asset_path(kDefaultModel).string());
  const EmotionVector emotion = parse_emotion(p.value_or("emotion", ""));
  const Backend backend = parse_backend(p.value_or("backend", "cpu"));
  // Every output's format is checked before any work, so a bad --points-out cannot
  // leave a PNG behind.
  require_extension(out, ".png", "--output");
  if (const auto pts = p.value("points-out")) require_point_extension(*pts, "--points-out");
  const FaceFiles files = face_files(p);
  refuse_outputs_over_inputs({{"--output", out}, {"--points-out", p.value_or("points-out", "")}},
                             {{"--face", files.image}, {"--fcp", files.points}, {"--model", model_path}});

  const NeutralFace input = load_neutral_face(p);
  const Image& face = input.image;
  const Shape& neutral = input.points;
  const std::string& face_path = input.files.image;
  const auto model = load_model(model_path);
  // Past this point the inputs were all read and checked; what fails now is the pair.
  const auto pair_problem = [&](const Error& e) {
    return FileError(model_path, std::string("on the face ") + input.files.points + ": " + e.what());
  };

  FaceRig rig;
  SynthesizedFace synthesized;
  try {
    rig = build_face_rig(neutral, face.width, face.height, synthesis_options(p));
    synthesized = synthesize_face(rig, *model, emotion);
  } catch (const DataError& e) {
    throw pair_problem(e);
  }
  const Shape& expressive = synthesized.points;
  const auto& folds = synthesized.foldovers;
  if (!folds.empty())
    std::fprintf(stderr,
                 "mien synth: warning: %zu triangle(s) fold over at this expression (points pass each "
                 "other); the warp shows them folded\n",
                 folds.size());

  Backend used = Backend::cpu;
  const Image result = render_on(backend, face, rig, synthesized, &used);
  // Both outputs or neither: a failure writing either leaves every existing file as it
  // was (a --points-out file that existed before is never removed).
  OutputTransaction outputs;
  if (const auto pts = p.value("points-out")) {
    if (std::filesystem::path(*pts).extension() == ".json")
      write_annotation(*pts, Annotation{expressive, std::filesystem::absolute(face_path)});
    else
      write_point_file(*pts, expressive);
  }
  save_png(out, result);
  outputs.commit();

  const double max_move = synthesized.largest_move_px;
  if (p.has("json")) {
    Json doc{{"command", "synth"},
             {"output", out},
             {"width", result.width},
             {"height", result.height},
             {"backend", used == Backend::gl ? "gl" : "cpu"},
             {"face", face_path},
             {"fcp", input.placed ? Json(placement_json(*input.placed)) : Json{{"source", "file"}, {"path", input.files.points}}},
             {"model", model_path},
             {"model_kind", model->kind()},
             {"emotion", emotion_json(emotion)},
             {"largest_move_px", max_move},
             {"foldovers", folds.size()},
             {"points", points_json(expressive)}};
    if (const auto pts = p.value("points-out")) doc["points_out"] = *pts;
    print_json(doc);
    return 0;
  }
  std::printf("wrote %s (%dx%d, %s, model %s, emotion %s, largest FCP move %.2f px)\n", out.c_str(),
              result.width, result.height, used == Backend::gl ? "gl" : "cpu", model->kind().c_str(),
              format_emotion(emotion).c_str(), max_move);
  return 0;
}

}  // namespace mien::cli
