#include "gui/text_fit.h"

namespace mien::gui {
namespace {

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

}  // namespace

std::string elide_to_width(const std::string& text, float max_width, const TextWidth& width) {
  if (width(text) <= max_width) return text;
  static constexpr std::string_view kEllipsis = "...";
  if (width(kEllipsis) > max_width) return {};
  // The widest prefix that fits with the ellipsis: widths grow with the prefix, so a
  // binary search over byte lengths, then back to a character boundary.
  std::size_t lo = 0, hi = text.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (width(text.substr(0, mid) + std::string(kEllipsis)) <= max_width) lo = mid;
    else hi = mid - 1;
  }
  while (lo > 0 && lo < text.size() && is_continuation(static_cast<unsigned char>(text[lo]))) --lo;
  return text.substr(0, lo) + std::string(kEllipsis);
}

}  // namespace mien::gui
