#pragma once
// Every JPEG mien reads is decoded here, by libjpeg-turbo (Debian libjpeg62-turbo): the
// header, the full picture (decode_image) and the 1/2, 1/4, 1/8 preview
// (decode_jpeg_scaled). Not stb_image: Debian 12's libstb is built with its assertions
// on, and a 559-byte JPEG with a bad Huffman table (tests/fuzz/crashes/jpeg) made it
// abort the process in stbi__jpeg_huff_decode. libjpeg-turbo reports every corrupt
// file as an error (OSS-Fuzz runs it continuously), is 3-5 times faster with its SIMD
// inverse DCT, and can scale while decoding.
//
// Errors come back as FileError "<where>: <prefix><libjpeg's message>". libjpeg's
// error_exit longjmps out of its own C frames only; no C++ object lives across the jump.

#include <string>

#include "mien/image.h"

namespace mien::jpeg {

struct Header {
  int width = 0;
  int height = 0;
  int components = 0;  ///< 1 grey, 3 colour (YCbCr or RGB), 4 CMYK / YCCK
};

/// The frame header only (nothing decoded). FileError naming `where` if it cannot be read.
Header read_header(const std::string& bytes, const std::string& where);

struct DecodeOptions {
  int denominator = 1;  ///< 1, 2, 4 or 8: each side divided by it while decoding
  bool preview = false;  ///< the fast integer inverse DCT and plain colour upsampling
  int channels = 0;      ///< 0 the file's (1 grey, 3 colour), else 1-4
  /// Told the fraction of the decode done (passes over the picture; a progressive JPEG
  /// has one per scan plus the output); false stops it with "decoding cancelled".
  const DecodeProgress* progress = nullptr;
  std::string error_prefix;  ///< put before libjpeg's message ("JPEG preview: ")
};

/// The picture at 1/denominator of each side: ceil(width / d) x ceil(height / d).
Image decode(const std::string& bytes, const std::string& where, const DecodeOptions& options);

}  // namespace mien::jpeg
