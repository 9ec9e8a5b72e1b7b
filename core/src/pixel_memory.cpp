#include "mien/pixel_memory.h"

#include <sys/mman.h>

#include <cstdint>

#include "mien/assert.h"

namespace mien {

namespace {

/// The block reserved (mapped, untouched) and advised into huge pages; pixels still empty.
Image reserve(int width, int height, int channels, std::size_t& bytes) {
  MIEN_ASSERT(width >= 0 && height >= 0 && channels >= 1 && channels <= 4, "allocate_image: size and 1 to 4 channels");
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels);
  image.pixels.reserve(bytes);  // above malloc's mmap threshold: a mapping of its own, no page touched yet
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(image.pixels.data());
  const std::uintptr_t first = (begin + kHuge - 1) / kHuge * kHuge, last = (begin + bytes) / kHuge * kHuge;
  // Only the whole 2 MB pages inside the block: its ends may share pages with other
  // memory. A refusal (THP off, an older kernel) costs nothing but the speed.
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
  return image;
}

}  // namespace

Image allocate_image(int width, int height, int channels) {
  std::size_t bytes = 0;
  Image image = reserve(width, height, channels, bytes);
  image.pixels.resize(bytes);  // the zero fill
  return image;
}

Image allocate_image(int width, int height, int channels, const std::function<bool(double)>& progress) {
  std::size_t bytes = 0;
  Image image = reserve(width, height, channels, bytes);
  constexpr int kSteps = 32;
  for (int k = 1; k <= kSteps; ++k) {
    image.pixels.resize(bytes / kSteps * static_cast<std::size_t>(k) + (k == kSteps ? bytes % kSteps : 0));
    if (progress && !progress(static_cast<double>(k) / kSteps)) return Image{};
  }
  return image;
}

}  // namespace mien
