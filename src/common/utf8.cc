#include "src/common/utf8.h"

#include <cstdio>

#include "src/common/errors.h"

namespace mrms {
namespace {

// Offset of the first byte that does not start a well-formed sequence, or npos.
size_t first_invalid(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) {
      ++i;
      continue;
    }
    // sequence length and the range of the second byte (RFC 3629, table 3-7 of Unicode):
    // the narrowed ranges exclude overlong forms, surrogates and code points > U+10FFFF
    int len = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
      len = 2;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
      len = 3;
      if (b0 == 0xE0) lo = 0xA0;
      if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
      len = 4;
      if (b0 == 0xF0) lo = 0x90;
      if (b0 == 0xF4) hi = 0x8F;
    } else {
      return i;  // a continuation byte, 0xC0, 0xC1 or 0xF5..0xFF
    }
    if (i + static_cast<size_t>(len) > s.size()) return i;
    const auto b1 = static_cast<unsigned char>(s[i + 1]);
    if (b1 < lo || b1 > hi) return i;
    for (int k = 2; k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if (b < 0x80 || b > 0xBF) return i;
    }
    i += static_cast<size_t>(len);
  }
  return std::string_view::npos;
}

}  // namespace

bool is_valid_utf8(std::string_view text) { return first_invalid(text) == std::string_view::npos; }

void require_utf8(std::string_view text, const std::string& what) {
  const size_t at = first_invalid(text);
  if (at == std::string_view::npos) return;
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[at])));
  throw InputError(what + ": expected UTF-8 text, got an invalid byte " + hex + " at byte " + std::to_string(at + 1));
}

}  // namespace mrms
