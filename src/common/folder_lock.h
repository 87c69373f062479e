#pragma once
// One writer per output: an exclusive lock on a path that a tool writes, held while it
// stages and commits its results (staged_output.h's OutputFolder takes it).
//
// The lock is flock(2) on a hidden file next to the target, ".<name>.lock". The kernel
// releases it when the process ends, however it ends (exit, exception, SIGKILL): the lock
// lives on the open descriptor, not in the file's existence, so a killed writer never blocks
// the next run. The holder records "PID HOST" in the file, which a refused writer names. A
// normal release removes the file; one left by a killed writer is harmless (the next
// writer locks it again) and is hidden from shell globs. The descriptor is close-on-exec:
// a child (ffmpeg, gnuplot) cannot keep the lock alive after its parent died.
//
// flock works across processes of one host; on NFS, Linux maps it to a POSIX record
// lock that the server arbitrates, so writers on several hosts of one cluster exclude
// each other too (the PID and host in the message tell which run holds it).

#include <filesystem>
#include <string>

namespace mrms {

class FolderLock {
 public:
  // Locks target (a file or folder path; it need not exist, its parent folder must).
  // Throws OutputError naming target and the holder ("being written by PID 123 on host
  // h") if another process holds the lock, or naming the lock file if it cannot be made.
  explicit FolderLock(const std::filesystem::path& target);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // The lock file, ".<name>.lock" beside target.
  const std::filesystem::path& lock_file() const { return lock_file_; }

  // Releases now (idempotent): removes the lock file, then closes the descriptor.
  void release();

 private:
  std::filesystem::path lock_file_;
  int fd_{-1};
};

// ".<name>.lock" beside target.
std::filesystem::path lock_file_for(const std::filesystem::path& target);

}  // namespace mrms
