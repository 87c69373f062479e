#ifndef MRMS_SIM_RENDER_SUBPROCESS_H_
#define MRMS_SIM_RENDER_SUBPROCESS_H_

// Running the external programs the render layer relies on (ffmpeg, gnuplot) as child
// processes, without a shell, so arguments need no quoting and failures can be reported.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace mrms::render {

// Whether an external tool the render layer needs can be used; message says why not.
struct ToolStatus {
  bool available{false};
  std::string message;  // human-readable; on success names the program found
};

// How a child process ended.
struct ProcessExit {
  bool launched{false};      // false: the program could not be started at all
  int exit_code{-1};         // exit status, valid when term_signal == 0
  int term_signal{0};        // signal that terminated the child, 0 if it exited
  std::string launch_error;  // why it could not be started (when !launched)
  std::string stdout_text;   // captured standard output (empty for PipedProcess)
  std::string stderr_text;   // captured standard error

  // True if the program started and exited with status 0.
  bool succeeded() const { return launched && term_signal == 0 && exit_code == 0; }

  // One-line description such as "exit status 1" or "terminated by signal 9".
  std::string describe() const;
};

// Absolute path of an executable: name itself if it contains '/', otherwise the first match
// on PATH. Empty if none is found or it is not executable.
std::filesystem::path find_executable(const std::string& name);

// Runs argv (argv[0] searched on PATH) with stdin from /dev/null, waits for it and
// captures stdout and stderr. Never throws for a failing child; see ProcessExit.
ProcessExit run_process(const std::vector<std::string>& argv);

// A child process fed through a pipe on its standard input; its stdout and stderr are
// captured to an anonymous temporary file and returned by finish().
// Not copyable; the destructor terminates a child that was not finished.
class PipedProcess {
 public:
  // Starts argv. Throws std::runtime_error naming the program if it cannot be started.
  explicit PipedProcess(const std::vector<std::string>& argv);
  ~PipedProcess();
  PipedProcess(const PipedProcess&) = delete;
  PipedProcess& operator=(const PipedProcess&) = delete;

  // Writes size bytes to the child's stdin. Returns false if the child has closed its end
  // (broken pipe); SIGPIPE is blocked and consumed on the calling thread meanwhile, so a
  // dying child never kills the caller.
  bool write_all(const void* data, std::size_t size);

  // Closes the child's stdin, waits for it to exit and returns how it ended.
  ProcessExit finish();

  // Sends SIGTERM, waits for the child and discards its output. No-op once finished.
  void terminate();

 private:
  pid_t pid_{-1};
  int stdin_fd_{-1};
  std::FILE* log_{nullptr};  // the child's stdout + stderr
};

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_SUBPROCESS_H_
