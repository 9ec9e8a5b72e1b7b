#include "gui/warm_memory.h"

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace mien::gui {

void WarmMemory::keep_freed_blocks() {
  // 32 MB is glibc's ceiling for the threshold (HEAP_MAX_SIZE / 2 on 64-bit); a
  // 2048x2048 texture is 16.8 MB. Setting it also stops glibc moving it on its own.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

std::size_t WarmMemory::texture_bytes(int width, int height) {
  return static_cast<std::size_t>(width + 64) * static_cast<std::size_t>(height + 64) * 4u;
}

bool WarmMemory::warm(std::size_t block_bytes, int count, double budget_ms) {
  if (block_bytes != block_bytes_) {
    release();
    block_bytes_ = block_bytes;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  while (static_cast<int>(blocks_.size()) < count || (!blocks_.empty() && blocks_.back().touched < block_bytes_)) {
    if (blocks_.empty() || blocks_.back().touched >= block_bytes_) {
      auto* data = static_cast<unsigned char*>(std::malloc(block_bytes_));  // not touched yet: no faults
      if (!data) return true;  // no memory to spare: the allocation will fault as before
      blocks_.push_back({data, 0});
    }
    Block& b = blocks_.back();
    // 256 pages, then look at the clock: a fault here is a few microseconds.
    const std::size_t end = std::min(block_bytes_, b.touched + 256 * page);
    for (std::size_t i = b.touched; i < end; i += page) static_cast<volatile unsigned char*>(b.data)[i] = 0;
    b.touched = end;
    if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >= budget_ms)
      return static_cast<int>(blocks_.size()) >= count && blocks_.back().touched >= block_bytes_;
  }
  return true;
}

void WarmMemory::release() {
  for (Block& b : blocks_) std::free(b.data);
  blocks_.clear();
}

}  // namespace mien::gui
