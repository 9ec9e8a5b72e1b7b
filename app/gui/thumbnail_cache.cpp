#include "gui/thumbnail_cache.h"

#include <algorithm>

#include "gui/background_job.h"
#include "mien/image_preview.h"
#include "mien/paths.h"

namespace mien::gui {

Image thumbnail_of(const Image& source, int max_side) {
  const Image rgba = convert_channels(source, 4);
  const int longer = std::max(rgba.width, rgba.height);
  const double s = longer > max_side ? static_cast<double>(max_side) / longer : 1.0;
  const int w = std::max(1, static_cast<int>(rgba.width * s)), h = std::max(1, static_cast<int>(rgba.height * s));
  Image out(w, h, 4);
  for (int y = 0; y < h; ++y) {
    const int y0 = y * rgba.height / h, y1 = std::max(y0 + 1, (y + 1) * rgba.height / h);
    for (int x = 0; x < w; ++x) {
      const int x0 = x * rgba.width / w, x1 = std::max(x0 + 1, (x + 1) * rgba.width / w);
      // Every source pixel of the block for small photos; a sparse grid of them for big ones.
      const int step = std::max(1, std::min(x1 - x0, y1 - y0) / 8);
      unsigned sum[4] = {0, 0, 0, 0}, n = 0;
      for (int yy = y0; yy < y1; yy += step)
        for (int xx = x0; xx < x1; xx += step, ++n)
          for (int c = 0; c < 4; ++c) sum[c] += rgba.at(xx, yy, c);
      for (int c = 0; c < 4; ++c) out.at(x, y, c) = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

ThumbnailCache::~ThumbnailCache() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void ThumbnailCache::request(const std::filesystem::path& photo) {
  std::lock_guard lock(mutex_);
  if (!asked_.insert(photo).second) return;
  todo_.push_back(photo);
  if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
  wake_.notify_one();
}

std::map<std::filesystem::path, Image> ThumbnailCache::take_ready() {
  std::lock_guard lock(mutex_);
  std::map<std::filesystem::path, Image> out;
  out.swap(ready_);
  return out;
}

void ThumbnailCache::work() {
  lower_this_thread_priority();
  for (;;) {
    std::filesystem::path photo;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !todo_.empty(); });
      if (stop_) return;
      photo = todo_.front();
      todo_.pop_front();
    }
    Image thumb;
    try {
      const std::string bytes = read_file(photo);
      const ImageInfo info = read_image_info(bytes, photo.string());
      // A JPEG several times the thumbnail's size is decoded at 1/2 to 1/8 (image_preview.h).
      const int d = info.format == ImageFormat::jpeg ? preview_denominator(info.width, info.height, 4 * max_side_) : 1;
      thumb = thumbnail_of(d > 1 ? decode_jpeg_scaled(bytes, photo.string(), d) : decode_image(bytes, photo.string()), max_side_);
    } catch (const std::exception&) {
      // An unreadable photo gets no thumbnail; opening it names the problem.
    }
    std::lock_guard lock(mutex_);
    ready_[photo] = std::move(thumb);
  }
}

}  // namespace mien::gui
