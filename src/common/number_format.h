#pragma once
// How the suite writes a number: one set of functions for every writer (result files,
// MJCF, gnuplot data, reports, messages), so that the same value reads the same everywhere.
//
// The one NaN policy: a value that is not finite is written "nan", "inf" or "-inf" (never
// printf's "-nan", whose sign means nothing), which strtod, Python, NumPy and gnuplot read
// back - in data files and messages alike. Only a report table for people may say "n/a"
// instead (NonFinite::kNotAvailable), where a missing value is not a number to read back.

#include <string>

namespace mrms {

enum class NonFinite {
  kAsNumber,       // "nan", "inf", "-inf"
  kNotAvailable,   // "n/a" (report tables)
};

// x with 17 significant digits ("%.17g"): every IEEE double reads back as itself, so a file
// read back and written again is the same bytes.
std::string exact_number(double x);

// x with `digits` significant digits (printf "%.*g"; 9 by default, the result files'
// precision: a float32 or a measured force survives, a result diff stays readable).
std::string significant(double x, int digits = 9, NonFinite nf = NonFinite::kAsNumber);

// x with `digits` digits after the point (printf "%.*f").
std::string fixed(double x, int digits, NonFinite nf = NonFinite::kAsNumber);

// 100 x with a sign and `digits` digits after the point, then "%" ("+12.5%").
std::string signed_percent(double x, int digits = 1, NonFinite nf = NonFinite::kAsNumber);

// x in a printf format with one floating-point conversion and any text around it
// ("%.2e", "%.0f mm/s", "%+.1f %%"), for the forms above do not cover; a value that is not
// finite takes the policy's spelling in the conversion's place, the text around it kept.
std::string formatted(const char* format, double x, NonFinite nf = NonFinite::kAsNumber);

}  // namespace mrms
