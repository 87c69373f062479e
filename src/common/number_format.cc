#include "src/common/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace mrms {

namespace {

// the one spelling of a value that is not finite
std::string non_finite(double x, NonFinite nf) {
  if (nf == NonFinite::kNotAvailable) return "n/a";
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

std::string printed(const char* format, int digits, double x) {
  char buf[512];  // "%.*f" of 1e308 has 309 digits before the point
  std::snprintf(buf, sizeof buf, format, digits, x);
  return buf;
}

}  // namespace

std::string exact_number(double x) { return significant(x, 17); }

std::string significant(double x, int digits, NonFinite nf) {
  return std::isfinite(x) ? printed("%.*g", digits, x) : non_finite(x, nf);
}

std::string fixed(double x, int digits, NonFinite nf) {
  return std::isfinite(x) ? printed("%.*f", digits, x) : non_finite(x, nf);
}

std::string formatted(const char* format, double x, NonFinite nf) {
  if (std::isfinite(x)) {
    char buf[512];
    std::snprintf(buf, sizeof buf, format, x);
    return buf;
  }
  // the text with the one conversion replaced by the spelling ("%%" is a percent sign)
  std::string out;
  for (const char* p = format; *p; ++p) {
    if (*p != '%') {
      out += *p;
    } else if (p[1] == '%') {
      out += '%';
      ++p;
    } else {
      while (p[1] && !std::strchr("aAeEfFgG", p[1])) ++p;  // flags, width, precision
      if (p[1]) ++p;
      out += non_finite(x, nf);
    }
  }
  return out;
}

std::string signed_percent(double x, int digits, NonFinite nf) {
  return std::isfinite(x) ? printed("%+.*f", digits, 100.0 * x) + "%" : non_finite(x, nf);
}

}  // namespace mrms
