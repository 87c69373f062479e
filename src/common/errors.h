#pragma once
// Error kinds shared by the whole suite.
//
// Three kinds of failure (see style.md): bad user input throws InputError (tools turn it
// into a message and exit status 2); a violated internal invariant is an always-on check
// (MRMS_CHECK, aborts with file:line); an expected outcome (singular posture, no contact)
// is a status value returned to the caller.

#include <stdexcept>
#include <string>

namespace mrms {

// Bad user input: a file, option or value that is not what was expected. The message
// names what was wrong and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Aborts with a message when an internal invariant is violated (always on, also in
// release builds: these guard the correctness of safety numbers).
[[noreturn]] void check_failed(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace mrms

#define MRMS_CHECK(cond, msg)                                       \
  do {                                                              \
    if (!(cond)) ::mrms::check_failed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
