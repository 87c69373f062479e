#pragma once
// UTF-8 checks for text that ends up in result files: the JSON writer (nlohmann::json)
// throws on invalid UTF-8, so user text is checked where it enters the program.

#include <string>
#include <string_view>

namespace mrms {

// True if text is well-formed UTF-8 (no overlong forms, surrogates or code points above
// U+10FFFF).
bool is_valid_utf8(std::string_view text);

// text with every byte outside printable ASCII written as \xHH: safe to print in a message.
std::string escaped_bytes(std::string_view text);

// Throws InputError "<what>: expected UTF-8 text, got '<escaped>'" unless text is valid.
void check_utf8(std::string_view text, const std::string& what);

}  // namespace mrms
