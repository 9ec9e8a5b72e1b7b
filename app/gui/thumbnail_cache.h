#pragma once
// Small copies of the queue's photos for its strip, made on a thread of their own (a
// folder of large photos takes seconds to decode; the strip fills in as they come).
// No GL here: the strip uploads what is ready (queue_panel.cpp).

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "mien/image.h"

namespace mien::gui {

class ThumbnailCache {
 public:
  explicit ThumbnailCache(int max_side = 64) : max_side_(max_side) {}
  ~ThumbnailCache();
  ThumbnailCache(const ThumbnailCache&) = delete;
  ThumbnailCache& operator=(const ThumbnailCache&) = delete;

  /// Asks for `photo`'s thumbnail (once; later calls are free).
  void request(const std::filesystem::path& photo);
  /// Thumbnails finished since the last call (RGBA, longer side max_side); an empty
  /// Image for a photo that could not be read.
  std::map<std::filesystem::path, Image> take_ready();

 private:
  void work();
  int max_side_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::filesystem::path> todo_;
  std::set<std::filesystem::path> asked_;
  std::map<std::filesystem::path, Image> ready_;
  bool stop_ = false;
  std::thread worker_;
};

/// `image` scaled (box filter, any factor) so that its longer side is `max_side`, as RGBA.
Image thumbnail_of(const Image& image, int max_side);

}  // namespace mien::gui
