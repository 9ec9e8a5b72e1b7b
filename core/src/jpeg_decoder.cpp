#include "jpeg_decoder.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <exception>
#include <new>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

#include "mien/assert.h"
#include "mien/error.h"
#include "mien/pixel_memory.h"

namespace mien::jpeg {
namespace {

/// More scans than any encoder writes (a progressive JPEG has about ten). Each scan can
/// touch every block of the picture, so a small hostile file of thousands of empty scans
/// would otherwise keep the decoder busy for minutes (libjpeg-turbo's djpeg offers the
/// same guard as -maxscans).
constexpr int kMaxScans = 1000;

/// Plain data only: libjpeg's error_exit longjmps back into run(), and nothing that
/// needs a destructor may be skipped by that jump.
struct ErrorManager {
  jpeg_error_mgr pub;  // first: libjpeg hands us &pub, we cast back
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  bool cancelled;
  bool too_many_scans;
};

[[noreturn]] void on_error(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

void no_output(j_common_ptr) {}  // warnings (e.g. "extraneous bytes before marker") are not printed

/// Errors longjmp to err.jump with their message, warnings are dropped. Set before the
/// setjmp, so that a jump finds cinfo.err in place.
void report_errors_to(jpeg_decompress_struct& cinfo, ErrorManager& err) {
  cinfo.err = jpeg_std_error(&err.pub);
  err.pub.error_exit = on_error;
  err.pub.output_message = no_output;
}

/// The decompressor, reading `bytes` from memory (after the setjmp: it can fail).
void open_reader(jpeg_decompress_struct& cinfo, const std::string& bytes) {
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
}

/// What the progress monitor needs. `thrown` catches an exception from the caller's
/// progress function: it is rethrown once libjpeg has been cleaned up, never unwound
/// through libjpeg's C frames.
struct ProgressManager {
  jpeg_progress_mgr pub;  // first, as above
  ErrorManager* err;
  const DecodeProgress* progress;
  std::exception_ptr* thrown;
  double done;         // the largest fraction reported so far
  double next_report;  // report again from this fraction on
};

[[noreturn]] void stop(ProgressManager& pm) {
  pm.err->cancelled = true;
  std::longjmp(pm.err->jump, 1);
}

void on_progress(j_common_ptr common) {
  auto& pm = *reinterpret_cast<ProgressManager*>(common->progress);
  const auto* cinfo = reinterpret_cast<j_decompress_ptr>(common);
  if (cinfo->input_scan_number > kMaxScans) {
    pm.err->too_many_scans = true;
    std::longjmp(pm.err->jump, 1);
  }
  if (!pm.progress) return;
  // libjpeg counts passes over the picture: one for a baseline JPEG, input then output
  // for a progressive one. Its pass_limit for the input is an estimate it may raise, so
  // the fraction is kept from going back, and below 1 until the caller says done.
  const jpeg_progress_mgr& p = pm.pub;
  if (p.total_passes <= 0 || p.pass_limit <= 0) return;
  const double in_pass = std::clamp(static_cast<double>(p.pass_counter) / static_cast<double>(p.pass_limit), 0.0, 1.0);
  const double fraction = std::min(0.999, (p.completed_passes + in_pass) / p.total_passes);
  if (fraction < pm.next_report) return;
  pm.done = std::max(pm.done, fraction);
  pm.next_report = pm.done + 1.0 / 64;
  bool go_on = false;
  try {
    go_on = (*pm.progress)(pm.done);
  } catch (...) {
    *pm.thrown = std::current_exception();
  }
  if (!go_on) stop(pm);
}

J_COLOR_SPACE output_space(int channels, int components) {
  if (components == 4) return JCS_CMYK;  // CMYK or YCCK: converted to RGB by us (libjpeg does not)
  if (channels == 0) return components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  if (channels <= 2) return JCS_GRAYSCALE;  // colour to grey: the JPEG's own luma (Y)
  return channels == 4 ? JCS_EXT_RGBA : JCS_RGB;
}

/// Adobe's CMYK JPEGs (Photoshop) store the inks inverted (255 = no ink), which is what
/// saw_Adobe_marker tells; then R = C K / 255 and so on.
Image cmyk_to_rgb(const Image& cmyk, bool inverted) {
  Image rgb(cmyk.width, cmyk.height, 3);
  const std::size_t count = static_cast<std::size_t>(cmyk.width) * static_cast<std::size_t>(cmyk.height);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* s = cmyk.pixels.data() + 4 * i;
    const int k = inverted ? s[3] : 255 - s[3];
    for (int c = 0; c < 3; ++c) {
      const int ink = inverted ? s[c] : 255 - s[c];
      rgb.pixels[3 * i + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>((ink * k + 127) / 255);
    }
  }
  return rgb;
}

struct Job {
  const std::string* bytes;
  const DecodeOptions* options;
  Image* out;
  bool cmyk;            // decoded as CMYK (a four-component file), to be made RGB
  bool adobe_inverted;  // ... with Adobe's inverted inks
};

/// The libjpeg session. False after a libjpeg error, a cancel or a refused allocation
/// (err says which); out is filled on true.
bool run(Job& job, ErrorManager& err, ProgressManager& pm) {
  jpeg_decompress_struct cinfo{};
  report_errors_to(cinfo, err);
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  open_reader(cinfo, *job.bytes);
  pm.pub.progress_monitor = on_progress;
  cinfo.progress = &pm.pub;
  jpeg_read_header(&cinfo, TRUE);
  const DecodeOptions& o = *job.options;
  cinfo.out_color_space = output_space(o.channels, cinfo.num_components);
  cinfo.scale_num = 1;
  cinfo.scale_denom = static_cast<unsigned>(o.denominator);
  if (o.preview) {
    cinfo.dct_method = JDCT_IFAST;
    cinfo.do_fancy_upsampling = FALSE;
  }
  jpeg_start_decompress(&cinfo);
  job.cmyk = cinfo.out_color_space == JCS_CMYK;
  job.adobe_inverted = cinfo.saw_Adobe_marker;
  const int width = static_cast<int>(cinfo.output_width), height = static_cast<int>(cinfo.output_height);
  const int components = cinfo.output_components;
  bool allocated = true;
  try {
    *job.out = allocate_image(width, height, components);  // in huge pages: mien/pixel_memory.h
  } catch (const std::bad_alloc&) {
    allocated = false;
  }
  if (!allocated) {
    std::snprintf(err.message, sizeof err.message, "not enough memory for %d x %d pixels", width, height);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = job.out->row(static_cast<int>(cinfo.output_scanline));
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

}  // namespace

Header read_header(const std::string& bytes, const std::string& where) {
  ErrorManager err{};
  jpeg_decompress_struct cinfo{};
  report_errors_to(cinfo, err);
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    throw FileError(where, std::string("unreadable JPEG header (") + err.message + ")");
  }
  open_reader(cinfo, bytes);
  jpeg_read_header(&cinfo, TRUE);
  Header h;
  h.width = static_cast<int>(cinfo.image_width);
  h.height = static_cast<int>(cinfo.image_height);
  h.components = cinfo.num_components;
  jpeg_destroy_decompress(&cinfo);
  return h;
}

Image decode(const std::string& bytes, const std::string& where, const DecodeOptions& options) {
  MIEN_ASSERT(options.denominator == 1 || options.denominator == 2 || options.denominator == 4 ||
                  options.denominator == 8,
              "jpeg::decode: denominator 1, 2, 4 or 8");
  MIEN_ASSERT(options.channels >= 0 && options.channels <= 4, "jpeg::decode: channels 0 (the file's) to 4");
  ErrorManager err{};
  std::exception_ptr thrown;
  ProgressManager pm{};
  pm.err = &err;
  pm.progress = options.progress && *options.progress ? options.progress : nullptr;
  pm.thrown = &thrown;
  Image out;
  Job job{&bytes, &options, &out, false, false};
  if (!run(job, err, pm)) {
    if (thrown) std::rethrow_exception(thrown);
    if (err.cancelled) throw FileError(where, "decoding cancelled");
    if (err.too_many_scans)
      throw FileError(where, options.error_prefix + "corrupt JPEG (more than " + std::to_string(kMaxScans) + " scans)");
    throw FileError(where, options.error_prefix + "corrupt JPEG (" + err.message + ")");
  }
  if (job.cmyk) out = cmyk_to_rgb(out, job.adobe_inverted);
  // Grey + alpha (decoded grey) and grey or RGBA from CMYK: the rest of the way here.
  if (options.channels != 0 && out.channels != options.channels) out = convert_channels(out, options.channels);
  return out;
}

}  // namespace mien::jpeg
