#include "fuzz_parsers.h"

#include <filesystem>
#include <string>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/image_preview.h"
#include "mien/mesh.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/training_set.h"

namespace fs = std::filesystem;

namespace mien::fuzz {
namespace {

/// Pictures over this many pixels are not decoded here: decoding them is correct
/// (load_image allows 16384 x 16384), but a 1 GiB buffer per input would trip
/// libFuzzer's memory limit and be reported as a finding. The header checks still run.
constexpr long long kMaxFuzzPixels = 4096LL * 4096LL;

/// The name each input goes by: its extension picks the format, as a file's does, and
/// it is the file named in messages. Its folder does not exist, so a training set that
/// names annotation files by relative path gets "cannot open" for them, as on disk.
fs::path input_name(const std::string& extension) { return fs::path("/mien-fuzz-input") / ("input" + extension); }

bool too_many_pixels(const std::string& bytes) {
  try {
    const ImageInfo info = read_image_info(bytes, "header");
    return static_cast<long long>(info.width) * info.height > kMaxFuzzPixels;
  } catch (const mien::Error&) {
    return false;  // decode_image refuses it the same way
  }
}

}  // namespace

const std::vector<std::string>& parser_names() {
  static const std::vector<std::string> names{"annotation_json", "annotation_pts", "annotation_tem", "training_set",
                                              "model_rbn1",      "model_rbn2",     "model_additive", "triangles",
                                              "png",             "jpeg",           "schema"};
  return names;
}

bool run_parser(const std::string& name, const std::uint8_t* data, std::size_t size) {
  // From memory, through the same parsers the file readers call (read_file then
  // parse_*): no file per input, so a run reaches millions of inputs.
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (name == "annotation_json") {
      (void)parse_annotation(text, input_name(".json"));
    } else if (name == "annotation_pts") {
      (void)parse_point_file(text, input_name(".pts"));
    } else if (name == "annotation_tem") {
      (void)parse_point_file(text, input_name(".tem"));
    } else if (name == "training_set") {
      const TrainingSet set = parse_training_set(text, input_name(".json"));
      (void)set.training_samples();  // the checks that run when a set is trained
    } else if (name == "model_rbn1" || name == "model_rbn2" || name == "model_additive") {
      // One loader for the three kinds: the seed corpora differ, so each target
      // starts from (and mutates) its kind's fields.
      const auto model = parse_model(text, input_name(".json").string());
      std::vector<double> out(model->output_size());
      EmotionVector e{};
      e[0] = 0.5;
      model->displacement(e, out.data());
    } else if (name == "triangles") {
      (void)parse_triangles(text, input_name(".txt").string(), 40);
    } else if (name == "png" || name == "jpeg") {
      if (too_many_pixels(text)) return true;
      (void)decode_image(text, input_name(name == "png" ? ".png" : ".jpg").string());
    } else if (name == "schema") {
      (void)Schema::parse(text, input_name(".json").string());
    } else {
      return false;
    }
  } catch (const mien::Error&) {
    // A refused file: the expected outcome.
  }
  return true;
}

}  // namespace mien::fuzz
