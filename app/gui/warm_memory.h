#pragma once
// Memory faulted in ahead of a big texture allocation, a few milliseconds a frame.
// llvmpipe zero-fills every texture it allocates (a memset of fresh malloc'd memory),
// and on this VM the page faults of fresh memory cost about 3 ms per MB: 50 ms in the
// one glTexImage2D of a 2000x2000 texture, twice (the warp's source and its target),
// measured in the large-photo test's frame log and found in perf as memset page faults.
// Pages malloc hands out again after a free are already faulted in, and the memset is
// then 2 ms. So the renderer's caller touches blocks of the texture's size across
// frames, frees them just before it allocates the textures, and the driver's malloc
// (same thread, same arena) takes those warm pages.

#include <cstddef>
#include <vector>

namespace mien::gui {

class WarmMemory {
 public:
  WarmMemory() = default;
  ~WarmMemory() { release(); }
  WarmMemory(const WarmMemory&) = delete;
  WarmMemory& operator=(const WarmMemory&) = delete;

  /// Once per process, before the GL driver allocates textures: blocks up to 32 MB come
  /// from malloc's heap rather than their own mapping (a freed mapping is returned to the
  /// kernel, cold again), and freed memory at the heap's top stays mapped.
  static void keep_freed_blocks();

  /// Faults in `count` blocks of `block_bytes` (what will be freed for the textures),
  /// stopping once `budget_ms` is spent. True when all are warm. Blocks of another size
  /// are freed first.
  bool warm(std::size_t block_bytes, int count, double budget_ms);
  /// Frees the blocks: the next allocations of this thread take their pages.
  void release();

  /// llvmpipe's storage for a w x h texture, rounded up (4 bytes a texel, padded rows).
  static std::size_t texture_bytes(int width, int height);

 private:
  struct Block {
    unsigned char* data = nullptr;
    std::size_t touched = 0;
  };
  std::size_t block_bytes_ = 0;
  std::vector<Block> blocks_;
};

}  // namespace mien::gui
