#include "mien/assert.h"

#include <cstdio>
#include <cstdlib>

namespace mien::detail {

void assertion_failed(const char* file, int line, const char* condition, const std::string& what) {
  std::fprintf(stderr, "mien: internal error at %s:%d: %s (%s failed)\n", file, line, what.c_str(), condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace mien::detail
