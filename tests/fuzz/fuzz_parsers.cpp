#include "fuzz_parsers.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <stb_image.h>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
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

/// One scratch folder per process, on tmpfs when there is one (a file per input).
const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("mien-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  // Removed at exit (libFuzzer and the replay driver both end through exit()).
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup;
  return dir;
}

fs::path write_input(const std::string& extension, const std::uint8_t* data, std::size_t size) {
  const fs::path p = scratch_dir() / ("input" + extension);
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("fuzz driver: cannot write " + p.string());
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return p;
}

bool too_many_pixels(const std::uint8_t* data, std::size_t size) {
  int w = 0, h = 0, c = 0;
  if (size > 0x7fffffff || !stbi_info_from_memory(data, static_cast<int>(size), &w, &h, &c)) return false;
  return static_cast<long long>(w) * h > kMaxFuzzPixels;
}

}  // namespace

const std::vector<std::string>& parser_names() {
  static const std::vector<std::string> names{"annotation_json", "annotation_pts", "annotation_tem", "training_set",
                                              "model_rbn1",      "model_rbn2",     "model_additive", "triangles",
                                              "png",             "jpeg",           "schema"};
  return names;
}

bool run_parser(const std::string& name, const std::uint8_t* data, std::size_t size) {
  try {
    if (name == "annotation_json") {
      const fs::path p = write_input(".json", data, size);
      (void)read_annotation(p);
    } else if (name == "annotation_pts") {
      (void)read_point_file(write_input(".pts", data, size));
    } else if (name == "annotation_tem") {
      (void)read_point_file(write_input(".tem", data, size));
    } else if (name == "training_set") {
      const TrainingSet set = read_training_set(write_input(".json", data, size));
      (void)set.training_samples();  // the checks that run when a set is trained
    } else if (name == "model_rbn1" || name == "model_rbn2" || name == "model_additive") {
      // One loader for the three kinds: the seed corpora differ, so each target
      // starts from (and mutates) its kind's fields.
      const auto model = load_model(write_input(".json", data, size));
      std::vector<double> out(model->output_size());
      EmotionVector e{};
      e[0] = 0.5;
      model->displacement(e, out.data());
    } else if (name == "triangles") {
      (void)read_triangles(write_input(".txt", data, size).string(), 40);
    } else if (name == "png" || name == "jpeg") {
      if (too_many_pixels(data, size)) return true;
      (void)load_image(write_input(name == "png" ? ".png" : ".jpg", data, size));
    } else if (name == "schema") {
      (void)Schema::load(write_input(".json", data, size));
    } else {
      return false;
    }
  } catch (const mien::Error&) {
    // A refused file: the expected outcome.
  }
  return true;
}

}  // namespace mien::fuzz
