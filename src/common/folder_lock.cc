#include "src/common/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "src/common/errors.h"
#include "src/common/staged_output.h"

namespace mrms {
namespace fs = std::filesystem;

namespace {

// What the holder wrote into the lock file ("PID HOST"), or "" if it has not yet.
std::string holder_of(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string describe_holder(const std::string& holder) {
  const size_t sp = holder.find(' ');
  if (holder.empty() || sp == std::string::npos) return "another run (it has not yet recorded its PID)";
  return "PID " + holder.substr(0, sp) + " on host " + holder.substr(sp + 1);
}

}  // namespace

fs::path lock_file_for(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string name(1, '.');
  name += target.filename().string();
  name += ".lock";
  return dir / name;
}

FolderLock::FolderLock(const fs::path& target) : lock_file_(lock_file_for(target)) {
  // The previous holder removes the file while it still holds the lock; a writer that opened
  // the old file and then got its lock holds a lock on a file nobody else can find. So the
  // lock counts only if the path still names the locked file; else open it again.
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw OutputError("cannot create the lock file '" + lock_file_.string() + "' for '" + target.string() +
                        "': " + io_error_reason(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string holder = holder_of(fd);
      ::close(fd);
      if (e == EWOULDBLOCK) {
        throw OutputError("output '" + target.string() + "' is being written by " + describe_holder(holder) +
                          "; wait for that run to end or choose another --out (lock: '" + lock_file_.string() + "')");
      }
      throw OutputError("cannot lock '" + lock_file_.string() + "' for '" + target.string() + "': " + io_error_reason(e));
    }
    struct stat held, named;
    if (::fstat(fd, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
    // a file replaced this often means something else is deleting it: not a lock we can hold
    if (attempt > 100) throw OutputError("cannot hold the lock '" + lock_file_.string() + "': it keeps being removed");
  }
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  const std::string who = std::to_string(::getpid()) + " " + host + "\n";
  // best effort: the lock is the flock itself, the text only names its holder
  const bool recorded = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, who.data(), who.size(), 0) > 0;
  (void)recorded;
}

FolderLock::~FolderLock() { release(); }

void FolderLock::release() {
  if (fd_ < 0) return;
  ::unlink(lock_file_.c_str());  // while still holding it (see the constructor)
  ::close(fd_);
  fd_ = -1;
}

}  // namespace mrms
