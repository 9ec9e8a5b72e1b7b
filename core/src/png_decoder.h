#pragma once
// Every PNG mien reads is decoded here, by libpng (Debian libpng16). Not stb_image, for
// the reason jpeg_decoder.h gives: Debian 12's libstb is built with its assertions on,
// so an input its decoder does not expect ends the process instead of failing, and the
// fuzzer cannot see inside it (a system library is not instrumented). libpng checks
// every chunk's CRC, refuses what it cannot read with a message, and reads row by row,
// so the progress follows the work.
//
// The pixels are what the file holds, 8 bits a channel: palettes expanded, grey below
// 8 bits scaled up, 16 bits cut to their high byte (as stb_image did), a tRNS chunk made
// an alpha channel; no gamma or colour-profile conversion. Errors come back as FileError
// "<where>: corrupt PNG (<libpng's message>)"; libpng's error handler longjmps out of its
// own C frames only, and no C++ object lives across the jump.

#include <string>

#include "mien/image.h"

namespace mien::png {

struct Header {
  int width = 0;
  int height = 0;
  int channels = 0;  ///< what decode gives for channels 0: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
};

/// The header chunks only (nothing decoded). FileError naming `where` if they cannot be read.
Header read_header(const std::string& bytes, const std::string& where);

/// The picture; `channels` 0 keeps the file's count, 1-4 converts (convert_channels).
/// `progress` (may be null or empty) is told the fraction of rows read; false stops the
/// decode with "decoding cancelled".
Image decode(const std::string& bytes, const std::string& where, int channels, const DecodeProgress* progress);

}  // namespace mien::png
