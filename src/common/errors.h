#pragma once
// Error kinds shared by the whole suite, and the one exit-status policy of its tools.
//
// Three kinds of failure, each handled its own way: bad user input throws InputError (tools turn it
// into a message and exit status 2); a violated internal invariant is an always-on check
// (MRMS_CHECK, aborts with file:line); an expected outcome (singular posture, no contact)
// is a status value returned to the caller. Two more exceptions carry failures outside the
// program's control: OutputError (the file system refused an output: exit 2, with the
// path) and ExternalToolError (ffmpeg, gnuplot failed: exit 4).

#include <stdexcept>
#include <string>

namespace mrms {

// Bad user input: a file, option or value that is not what was expected. The message
// names what was wrong and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output could not be written (missing folder, no permission, disk full). The
// message names the path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An external program (ffmpeg, gnuplot) failed or could not be run.
class ExternalToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exit statuses of every tool (README "Exit status").
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternal = 1,      // a bug: an exception nobody expected
  kExitBadInput = 2,      // InputError, OutputError, command-line errors
  kExitMujoco = 3,        // MuJoCo reported an error (mujoco_adapter.h handlers)
  kExitExternalTool = 4,  // ExternalToolError
};

// Maps the exception being handled (call only inside a catch block) to its exit status
// and prints "<tool>: error: <message>" (or "<tool>: internal error: ...") on stderr.
int report_current_exception(const std::string& tool);

// Aborts with a message when an internal invariant is violated (always on, also in
// release builds: these guard the correctness of safety numbers).
[[noreturn]] void check_failed(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace mrms

#define MRMS_CHECK(cond, msg)                                       \
  do {                                                              \
    if (!(cond)) ::mrms::check_failed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
