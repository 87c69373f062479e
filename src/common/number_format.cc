#include "src/common/number_format.h"

#include <cstdio>

namespace mrms {

std::string exact_number(double x) {
  char buf[32];  // "-1.2345678901234567e-308": 24 characters
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace mrms
