#include "png_decoder.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

#include <png.h>

#include "mien/assert.h"
#include "mien/error.h"
#include "mien/pixel_memory.h"

namespace mien::png {
namespace {

/// Plain data only: libpng's error handler longjmps back into run().
struct Errors {
  char message[256];
  bool cancelled;
  bool out_of_memory;
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<Errors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // e.g. an ancillary chunk's bad CRC: it is dropped

struct Reader {
  const std::string* bytes;
  std::size_t at;
};

void read_bytes(png_structp png, png_bytep out, std::size_t count) {
  auto* reader = static_cast<Reader*>(png_get_io_ptr(png));
  if (reader->bytes->size() - reader->at < count) png_error(png, "the file ends inside a chunk");
  std::memcpy(out, reader->bytes->data() + reader->at, count);
  reader->at += count;
}

/// The file's own channel count once palettes and tRNS are expanded (see the header).
int file_channels(png_structp png, png_infop info) {
  const bool transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  switch (png_get_color_type(png, info)) {
    case PNG_COLOR_TYPE_GRAY: return transparency ? 2 : 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return transparency ? 4 : 3;  // RGB and palette
  }
}

struct Job {
  const std::string* bytes;
  bool header_only;
  const DecodeProgress* progress;  // null: no reports
  std::exception_ptr* thrown;      // an exception from the progress function, rethrown after cleanup
  Header header;
  Image* out;
};

/// Reports rows read to the caller's progress function, about every 1/64 of them.
/// False to stop (the function said so, or threw).
bool report(Job& job, double fraction, double& next_report) {
  if (!job.progress || fraction < next_report) return true;
  next_report = fraction + 1.0 / 64;
  try {
    return (*job.progress)(std::min(fraction, 0.999));
  } catch (...) {
    *job.thrown = std::current_exception();
    return false;
  }
}

/// The libpng session. False after a libpng error, a cancel or a refused allocation
/// (errors says which).
bool run(Job& job, Errors& errors) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  if (!png) {
    errors.out_of_memory = true;
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    errors.out_of_memory = true;
    return false;
  }
  Reader reader{job.bytes, 0};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, read_bytes);
  png_set_user_limits(png, static_cast<png_uint_32>(kMaxImageSide), static_cast<png_uint_32>(kMaxImageSide));
  png_read_info(png, info);
  job.header.width = static_cast<int>(png_get_image_width(png, info));
  job.header.height = static_cast<int>(png_get_image_height(png, info));
  job.header.channels = file_channels(png, info);
  if (job.header_only) {
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
  }
  png_set_expand(png);    // palette to RGB, grey below 8 bits to 8, tRNS to alpha
  png_set_strip_16(png);  // 16 bits: the high byte
  const int passes = png_set_interlace_handling(png);  // Adam7: each row read once a pass
  png_read_update_info(png, info);
  const int width = job.header.width, height = job.header.height;
  const int channels = static_cast<int>(png_get_channels(png, info));
  bool allocated = true;
  try {
    *job.out = allocate_image(width, height, channels);  // in huge pages: mien/pixel_memory.h
  } catch (const std::bad_alloc&) {
    allocated = false;
  }
  if (!allocated) {
    errors.out_of_memory = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const double rows = static_cast<double>(passes) * height;
  double next_report = 0;
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < height; ++y) {
      png_read_row(png, job.out->row(y), nullptr);
      if (!report(job, (pass * height + y + 1) / rows, next_report)) {
        errors.cancelled = true;
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
      }
    }
  png_read_end(png, nullptr);  // to IEND: the chunks after the pixels are checked too
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

Job make_job(const std::string& bytes, bool header_only, const DecodeProgress* progress, std::exception_ptr* thrown,
             Image* out) {
  Job job{};
  job.bytes = &bytes;
  job.header_only = header_only;
  job.progress = progress && *progress ? progress : nullptr;
  job.thrown = thrown;
  job.out = out;
  return job;
}

[[noreturn]] void throw_failure(const Errors& errors, const std::exception_ptr& thrown, const std::string& where) {
  if (thrown) std::rethrow_exception(thrown);
  if (errors.cancelled) throw FileError(where, "decoding cancelled");
  if (errors.out_of_memory) throw FileError(where, "not enough memory to decode the PNG");
  throw FileError(where, std::string("corrupt PNG (") + errors.message + ")");
}

}  // namespace

Header read_header(const std::string& bytes, const std::string& where) {
  Errors errors{};
  std::exception_ptr thrown;
  Job job = make_job(bytes, true, nullptr, &thrown, nullptr);
  if (!run(job, errors)) throw_failure(errors, thrown, where);
  return job.header;
}

Image decode(const std::string& bytes, const std::string& where, int channels, const DecodeProgress* progress) {
  MIEN_ASSERT(channels >= 0 && channels <= 4, "png::decode: channels 0 (the file's) to 4");
  Errors errors{};
  std::exception_ptr thrown;
  Image out;
  Job job = make_job(bytes, false, progress, &thrown, &out);
  if (!run(job, errors)) throw_failure(errors, thrown, where);
  if (channels != 0 && out.channels != channels) out = convert_channels(out, channels);
  return out;
}

}  // namespace mien::png
