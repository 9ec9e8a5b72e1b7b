#pragma once
// Preconditions that stay on in every build. A broken one is a bug in the caller, not
// bad input (that is mien::Error): the process prints where and what, got against
// expected, and aborts, in release builds as in debug ones and in the tests alike.
//
//   MIEN_ASSERT(!source.empty(), "warp: the source image is empty");
//   MIEN_ASSERT_EQ(to.size(), from.size(), "warp: one destination vertex per source vertex");
//
// prints e.g.
//   mien: internal error at .../core/src/warp.cpp:454: warp: one destination vertex per
//   source vertex: got 29, expected 30 (to.size() == from.size() failed)

#include <sstream>
#include <string>

namespace mien::detail {

[[noreturn]] void assertion_failed(const char* file, int line, const char* condition, const std::string& what);

template <class T>
std::string shown(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace mien::detail

#define MIEN_ASSERT(condition, what)                                                   \
  do {                                                                                 \
    if (!(condition)) [[unlikely]]                                                     \
      ::mien::detail::assertion_failed(__FILE__, __LINE__, #condition, (what));        \
  } while (false)

#define MIEN_ASSERT_EQ(got, expected, what)                                                               \
  do {                                                                                                    \
    const auto& mien_got_ = (got);                                                                        \
    const auto& mien_expected_ = (expected);                                                              \
    if (!(mien_got_ == mien_expected_)) [[unlikely]]                                                      \
      ::mien::detail::assertion_failed(__FILE__, __LINE__, #got " == " #expected,                         \
                                       std::string(what) + ": got " + ::mien::detail::shown(mien_got_) + \
                                           ", expected " + ::mien::detail::shown(mien_expected_));        \
  } while (false)
