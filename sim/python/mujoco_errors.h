#pragma once
// MuJoCo's errors and warnings inside a Python process. MuJoCo's default error handler
// ends the process (or waits for Enter on stdin), which must never happen to an
// interpreter: the module installs handlers that turn an error into a C++ exception
// (MujocoError, raised in Python as mrms.MujocoError) and collect warnings per thread (the
// bindings re-issue them as Python RuntimeWarnings once the call returns).
//
// Throwing from the handler unwinds through MuJoCo's C frames: libmujoco is built with
// unwind tables (.eh_frame), and C frames hold no destructors to run. The mjData a failed
// call used may be left mid-computation (its stack mark); the bindings discard it.

#include <stdexcept>
#include <string>
#include <vector>

namespace mrms::python {

// An error MuJoCo reported (mju_error), with MuJoCo's message.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers (process-wide; once, at import). Replaces any handler another
// extension (e.g. MuJoCo's own Python bindings) installed.
void install_mujoco_python_handlers();

// Warnings MuJoCo reported on this thread since the last call, and clears them.
std::vector<std::string> take_mujoco_warnings();

}  // namespace mrms::python
