#include "sim/render/subprocess.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mrms::render {

namespace {

// argv as the NUL-terminated char* array exec wants; the strings stay owned by the caller.
std::vector<char*> make_argv(const std::vector<std::string>& argv) {
  std::vector<char*> c_argv;
  c_argv.reserve(argv.size() + 1);
  for (const std::string& arg : argv) {
    c_argv.push_back(const_cast<char*>(arg.c_str()));
  }
  c_argv.push_back(nullptr);
  return c_argv;
}

std::string read_whole(std::FILE* file) {
  std::string text;
  if (file == nullptr) {
    return text;
  }
  std::fflush(file);
  std::rewind(file);
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0) {
    text.append(buffer, n);
  }
  return text;
}

// Waits for pid, retrying on EINTR, and fills the exit fields of result.
void wait_for(pid_t pid, ProcessExit& result) {
  int status = 0;
  pid_t waited = -1;
  do {
    waited = ::waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (waited < 0) {
    result.exit_code = -1;
    result.launch_error = std::string("waitpid failed: ") + std::strerror(errno);
    return;
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    result.term_signal = 0;
  } else if (WIFSIGNALED(status)) {
    result.term_signal = WTERMSIG(status);
  }
}

// Spawn file actions redirecting the three standard streams to the given descriptors.
struct Redirects {
  int stdin_fd;
  int stdout_fd;
  int stderr_fd;
};

// Starts argv with the redirections; returns 0 or an errno value.
int spawn(const std::vector<std::string>& argv, const Redirects& fds, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds.stdin_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds.stdout_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds.stderr_fd, STDERR_FILENO);

  // the child gets default signal handling even if the caller ignores SIGPIPE
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  sigset_t no_mask;
  sigemptyset(&no_mask);
  posix_spawnattr_setsigmask(&attributes, &no_mask);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  std::vector<char*> c_argv = make_argv(argv);
  const int error = ::posix_spawnp(&pid, c_argv[0], &actions, &attributes, c_argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return error;
}

}  // namespace

std::string ProcessExit::describe() const {
  if (!launched) {
    return "could not be started: " + launch_error;
  }
  if (term_signal != 0) {
    return "terminated by signal " + std::to_string(term_signal) + " (" +
           ::strsignal(term_signal) + ")";
  }
  return "exit status " + std::to_string(exit_code);
}

std::filesystem::path find_executable(const std::string& name) {
  if (name.empty()) {
    return {};
  }
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name) : std::filesystem::path();
  }
  const char* path_env = std::getenv("PATH");
  const std::string path_list = path_env != nullptr ? path_env : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path_list.size()) {
    std::size_t end = path_list.find(':', begin);
    if (end == std::string::npos) {
      end = path_list.size();
    }
    // an empty PATH entry means the current directory
    const std::string dir = end > begin ? path_list.substr(begin, end - begin) : ".";
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    begin = end + 1;
  }
  return {};
}

ProcessExit run_process(const std::vector<std::string>& argv) {
  ProcessExit result;
  if (argv.empty()) {
    result.launch_error = "empty command line";
    return result;
  }
  // temporary files rather than pipes: no deadlock however much either stream prints
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out == nullptr || err == nullptr || null_fd < 0) {
    result.launch_error = std::string("could not create capture files: ") + std::strerror(errno);
  } else {
    pid_t pid = -1;
    const int error = spawn(argv, {null_fd, ::fileno(out), ::fileno(err)}, pid);
    if (error != 0) {
      result.launch_error = argv[0] + ": " + std::strerror(error);
    } else {
      result.launched = true;
      wait_for(pid, result);
      result.stdout_text = read_whole(out);
      result.stderr_text = read_whole(err);
    }
  }
  if (null_fd >= 0) {
    ::close(null_fd);
  }
  if (out != nullptr) {
    std::fclose(out);
  }
  if (err != nullptr) {
    std::fclose(err);
  }
  return result;
}

PipedProcess::PipedProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) {
    throw std::invalid_argument("PipedProcess: expected a program name, got an empty command line");
  }
  int pipe_fds[2] = {-1, -1};
  // close-on-exec so that other children (e.g. a second encoder) do not hold our pipe open
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("could not create a pipe for ") + argv[0] + ": " +
                             std::strerror(errno));
  }
  log_ = std::tmpfile();
  if (log_ == nullptr) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw std::runtime_error(std::string("could not create a log file for ") + argv[0] + ": " +
                             std::strerror(errno));
  }
  const int error = spawn(argv, {pipe_fds[0], ::fileno(log_), ::fileno(log_)}, pid_);
  ::close(pipe_fds[0]);
  if (error != 0) {
    ::close(pipe_fds[1]);
    std::fclose(log_);
    log_ = nullptr;
    pid_ = -1;
    throw std::runtime_error(std::string("could not start ") + argv[0] + ": " +
                             std::strerror(error));
  }
  stdin_fd_ = pipe_fds[1];
}

PipedProcess::~PipedProcess() {
  terminate();
}

bool PipedProcess::write_all(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) {
    return false;
  }
  // block SIGPIPE on this thread only; the process-wide disposition stays the caller's
  sigset_t pipe_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_mask);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;

  const auto* bytes = static_cast<const unsigned char*>(data);
  bool broken = false;
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, bytes, size);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      broken = true;
      break;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }

  // consume the SIGPIPE our write raised so it is not delivered once unblocked
  if (broken && !was_pending) {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return !broken;
}

ProcessExit PipedProcess::finish() {
  ProcessExit result;
  if (pid_ < 0) {
    result.launch_error = "process already finished";
    return result;
  }
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  result.launched = true;
  wait_for(pid_, result);
  pid_ = -1;
  result.stderr_text = read_whole(log_);
  std::fclose(log_);
  log_ = nullptr;
  return result;
}

void PipedProcess::terminate() {
  if (pid_ < 0) {
    return;
  }
  ::kill(pid_, SIGTERM);
  finish();
}

}  // namespace mrms::render
