#pragma once
// Numbers written into result and model files: the shortest form that reads back as the
// same double ("%.17g": 17 significant digits round-trip every IEEE double), one definition
// for every writer (MJCF, CSV shards, gnuplot data), so that a file read back and written
// again is the same bytes.

#include <string>

namespace mrms {

// x with 17 significant digits ("%.17g"); inf and nan as printf writes them.
std::string exact_number(double x);

}  // namespace mrms
