#pragma once
// UTF-8 validation of text that ends up in result files: JSON holds Unicode text only, and
// the JSON writer throws on bytes that are not UTF-8. Names read from user files (URDF
// links and joints, paths, posture names) are checked when they are read, so that a bad
// byte is an input error naming its source, never an exception in the middle of writing.

#include <string>
#include <string_view>

namespace mrms {

// True if `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates
// U+D800..U+DFFF, nothing above U+10FFFF).
bool is_valid_utf8(std::string_view text);

// Throws InputError "<what>: expected UTF-8 text, got an invalid byte 0xNN at byte N" unless
// `text` is valid UTF-8.
void require_utf8(std::string_view text, const std::string& what);

}  // namespace mrms
