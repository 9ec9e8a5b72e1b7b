#pragma once
// Pixel memory for a decoder's output, in transparent huge pages. On this VM the first
// write to each 4 KB page of fresh memory is slow (about 4 ms per MB, 6 us a page, in
// the hypervisor as much as in the kernel: faulting the pages in beforehand with
// MADV_POPULATE_WRITE took 35 ms and left the zero fill as slow as before). An
// Image's zero fill of the 192 MB of an 8000x8000 RGB photo took 750-900 ms, all of it
// before the decoder's first row, while the app's progress sat at 0 (issue 13; the
// decode of the test's 2.6 MB JPEG after it took 130 ms). In 2 MB pages
// (madvise(MADV_HUGEPAGE); Debian's default THP mode is "madvise") the same fill takes
// 25-40 ms, or 300-600 ms the first time after a while, when the kernel has to compact
// memory for them (measured at load 3.5-4.5). The pixels are zero, as Image(w, h, c)
// makes them: a decoder that stops early or skips a pixel still leaves defined memory.

#include <functional>

#include "mien/image.h"

namespace mien {

/// Image(width, height, channels) in huge pages where the kernel offers them (a large
/// block's 2 MB-aligned inside); otherwise, and for small images, Image(w, h, c)
/// itself. std::bad_alloc as Image(w, h, c).
Image allocate_image(int width, int height, int channels);

/// The same, zero-filled in 32 steps, `progress` told the fraction done after each;
/// when it returns false the fill stops and the result is an empty Image. Freed, the
/// block's pages are taken again at once by the next allocation of its size: 20-25 ms
/// instead of 250-400 ms for 192 MB here, which lets the app fault a photo's memory in
/// with its progress shown before the decoder allocates it (app/gui/app_jobs.cpp).
Image allocate_image(int width, int height, int channels, const std::function<bool(double)>& progress);

}  // namespace mien
