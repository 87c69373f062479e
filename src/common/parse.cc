#include "src/common/parse.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "src/common/errors.h"

namespace mrms {

double parse_number(std::string_view text, const std::string& what) {
  const std::string s(text);
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool whole = !s.empty() && end == begin + s.size() && !std::isspace(static_cast<unsigned char>(s[0]));
  if (!whole || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(what + ": expected a finite number, got '" + s + "'");
  }
  return v;
}

std::vector<double> parse_number_list(std::string_view text, const std::string& what) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string_view field = text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    out.push_back(parse_number(field, what + " (item " + std::to_string(out.size() + 1) + ")"));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

long long parse_integer(std::string_view text, const std::string& what, long long lo, long long hi) {
  const std::string s(text);
  auto fail = [&]() -> long long {
    throw InputError(what + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s +
                     "'");
  };
  const size_t digits0 = !s.empty() && s[0] == '-' ? 1 : 0;
  if (s.size() == digits0) return fail();
  for (size_t i = digits0; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return fail();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno == ERANGE || end != s.c_str() + s.size() || v < lo || v > hi) return fail();
  return v;
}

double check_range(double x, const std::string& what, double lo, double hi, const std::string& unit) {
  if (!(x >= lo && x <= hi)) {
    std::ostringstream m;
    m << what << ": expected a value in [" << lo << ", " << hi << "]" << (unit.empty() ? "" : " ") << unit << ", got " << x;
    throw InputError(m.str());
  }
  return x;
}

}  // namespace mrms
