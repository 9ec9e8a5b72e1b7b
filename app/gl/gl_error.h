#pragma once
// The two exceptions the GL module throws, both mien::Error. No GL type appears here.
//
// They mean different things to a caller: GlUnavailable says no usable GL can be had,
// so a front end that has a CPU path (the CLI) uses it after a warning; GlFailure says
// GL was there and something of ours failed on it (a shader that does not compile, a GL
// error), which is a bug or a broken install to report, never to paper over.

#include "mien/error.h"

namespace mien::gl {

/// No usable GL on this machine: no OSMesa context, a context older than 3.3, no
/// function loader, or an image larger than the context's texture limit. Also thrown
/// when the environment variable MIEN_NO_GL is set (to anything but "" or "0"), which
/// acts out a machine without GL (the fallback's tests use it).
class GlUnavailable : public Error {
 public:
  using Error::Error;
};

/// GL is there but failed: a shader did not compile or link, or lacks a uniform the
/// renderer sets (what() names the shader file, the GLSL versions and the info log), a
/// shader file is missing, a GL call recorded an error (what() names the operation), or
/// a framebuffer is incomplete.
class GlFailure : public Error {
 public:
  using Error::Error;
};

}  // namespace mien::gl
