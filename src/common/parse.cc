#include "src/common/parse.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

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

}  // namespace mrms
