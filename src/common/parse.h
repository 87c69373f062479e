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

// Parses a decimal integer (optional leading '-', digits only: no exponent, fraction or
// spaces) in [lo, hi]; throws InputError "<what>: expected an integer in [lo, hi], got
// '<text>'" for anything else, including values that overflow 64 bits.
long long parse_integer(std::string_view text, const std::string& what, long long lo, long long hi);

// Throws InputError "<what>: expected a value in [lo, hi] <unit>, got x" unless
// lo <= x <= hi (NaN is outside every range).
double check_range(double x, const std::string& what, double lo, double hi, const std::string& unit);

}  // namespace mrms
