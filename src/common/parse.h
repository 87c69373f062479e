#pragma once
// Strict parsing of numbers typed by users: the whole token must be a finite number.

#include <string>
#include <string_view>
#include <vector>

namespace mrms {

// Parses one finite number; throws InputError "<what>: expected a number, got '<text>'".
double parse_number(std::string_view text, const std::string& what);

// Parses comma-separated finite numbers ("-1.8,0.2,3"); empty fields are rejected.
std::vector<double> parse_number_list(std::string_view text, const std::string& what);

}  // namespace mrms
