#pragma once
// Output written completely or not at all, for every tool.
//
// A result folder (OutputFolder) is whole or absent: the tool writes everything into a
// hidden staging folder next to the target and moves it into place at the very end, in
// one rename for a new folder, and for --force over an old result by exchanging the two
// folders atomically (renameat2 RENAME_EXCHANGE; where the file system lacks it: the old
// folder renamed aside, the new one renamed in), only then deleting the old one. A kill at
// any instant leaves the old folder or the new one complete under the target's name, plus
// hidden leftovers at most. While it stages and commits, the writer holds a lock on the
// target (folder_lock.h): a second writer of the same folder is refused naming the first.
//
// Single files (StagedFile, write_output_file, write_output_files: --save-mjcf, the
// shards of a split run that many writers put into one folder) are staged under a hidden
// partial name beside the target and renamed into place when complete.
//
// Hidden names: ".<target name>.partial-<pid>-XXXXXX[suffix]" (staged files and folders),
// ".<target name>.old-<pid>-XXXXXX" (an old folder set aside where the exchange is not
// supported), ".<target name>.lock". A failed run removes its partials (the destructors).
// A killed run leaves them; the next writer of the same folder removes them under the lock
// (every writer of it holds the lock, so they belong to dead runs). Partials of single
// files are not removed by later runs: on a folder shared by several hosts (sharded
// sweeps) a pid does not tell whether their writer is alive. They are safe to delete by
// hand when no run is writing, and shell globs such as shard-*-of-16.csv do not match them.
//
// Failures of the file system throw OutputError naming the path and the reason ("disk
// full" for ENOSPC); an output that exists and may not be replaced (no --force) is an
// InputError naming it, raised before any work.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "src/common/folder_lock.h"

namespace mrms {

// The reason for a failed file operation with errno e, as a message says it: "disk full"
// (ENOSPC), "disk quota exceeded" (EDQUOT), otherwise strerror's text.
std::string io_error_reason(int e);

// "" unless the file system holding path has no space left for this user; then
// "; disk full: no space left on the device of 'path'" (for the messages of external
// programs that failed to write there, which do not say why).
std::string disk_full_note(const std::filesystem::path& path);

// ".<name>.partial-<pid>-" for target: the prefix of every partial of this process.
std::string partial_prefix(const std::filesystem::path& target);

// Reserves a partial file for target in the target's directory (created empty, mode 0644).
// commit() renames it onto the target; otherwise the destructor removes it.
class StagedFile {
 public:
  // suffix is kept at the end of the partial name (e.g. ".mp4" for tools that look at
  // extensions). Throws OutputError for a path without a file name or a directory that
  // does not exist or is not writable.
  explicit StagedFile(const std::filesystem::path& target, const std::string& suffix = "");
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  // Where to write the data until commit().
  const std::filesystem::path& partial() const { return partial_; }
  const std::filesystem::path& target() const { return target_; }

  // Writes text to the partial file (replacing its content). Throws OutputError.
  void write(const std::string& text) const;

  // Atomically replaces the target with the partial file. Throws OutputError.
  void commit();

  // Removes the partial file now (idempotent).
  void discard();

 private:
  std::filesystem::path target_;
  std::filesystem::path partial_;
  bool pending_{true};
};

// Writes text to path (creating or truncating it) with the reasons of failure named:
// OutputError "cannot write 'path': disk full". Not atomic by itself.
void write_text(const std::filesystem::path& path, const std::string& text);

// Writes text to path through a partial file and a rename. Throws OutputError.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);

// A file of a result folder, as the folder's record lists it.
struct FolderEntry {
  std::string name;        // path relative to the folder, '/'-separated
  std::uintmax_t bytes{0};
};

// A result folder written whole or not at all (see the top of this header).
class OutputFolder {
 public:
  // The hook of the kill tests: with this environment variable set, the writer prints
  // "commit step NAME" on stderr and stops itself (SIGSTOP) at each step of commit(), so a
  // test sees the folder as a kill at that instant would leave it. Unset in normal use.
  static constexpr const char* kStopAtCommitStepsEnv = "MRMS_TEST_STOP_AT_COMMIT_STEPS";

  // Locks target, refuses to replace it unless force (InputError: "exists; use --force"),
  // and even with force unless it is an empty folder or holds one of `markers` (files every
  // result of the tool has), so that --force never deletes an unrelated folder. Then
  // removes the hidden leftovers of killed writers of target and creates the staging
  // folder: an unwritable place fails here, before any work. Missing parent folders are
  // created (and removed again if nothing is committed). Throws InputError for a target
  // that is not a folder name ('.', '..', '/', a symbolic link, a file) and OutputError
  // for what the file system refuses (including "being written by PID ... on host ...").
  OutputFolder(const std::filesystem::path& target, bool force, std::vector<std::string> markers);
  // Without commit(): removes the staging folder and the parents this object created.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // The folder as given (messages name it).
  const std::filesystem::path& target() const { return target_; }
  // The staging folder: every file of the result goes below it until commit().
  const std::filesystem::path& dir() const { return staging_; }
  std::filesystem::path file(const std::string& relative) const { return staging_ / relative; }
  // Writes a text file below the staging folder (subfolders created). Throws OutputError
  // naming the file under the target's name.
  void write(const std::string& relative, const std::string& text) const;
  // Every regular file below the staging folder, sorted by name (the folder's record).
  std::vector<FolderEntry> entries() const;

  // Makes the result durable (fsync of every file and folder below the staging folder),
  // moves it into place (see the top of this header), deletes the old result and releases
  // the lock. Throws OutputError; the target then holds the old result (or nothing).
  void commit();
  bool committed() const { return committed_; }

 private:
  void stop_at(const char* step) const;
  std::filesystem::path target_;   // as given
  std::filesystem::path path_;     // target without a trailing '/'
  std::filesystem::path staging_;
  std::vector<std::string> markers_;
  std::vector<std::filesystem::path> created_;  // parent folders this object made, outermost first
  std::unique_ptr<FolderLock> lock_;
  bool force_{false};
  bool committed_{false};
};

// Refuses to replace existing outputs unless force: InputError naming the first file of
// dir/names that exists ("... exists; use --force to overwrite or choose --out"). Writers
// of single files into a shared folder call it before the work starts, and
// write_output_files again when the files are written.
void refuse_existing_outputs(const std::filesystem::path& dir, const std::vector<std::string>& names, bool force);

// Refuses to replace the output folder target unless force, and even with force unless it
// is empty or holds one of `markers`. InputError naming the folder. (OutputFolder checks
// this itself; for checks before a long run that opens its folder later.)
void refuse_replacing_folder(const std::filesystem::path& target, bool force, const std::vector<std::string>& markers);

// The files of one run, staged together: write() puts each under its partial name in its
// folder below root (folders created as needed, root included), commit() renames them all
// into place once every one is complete. Without commit() the destructor removes the
// partials and the folders this object created, so a failed run leaves root as it was.
class StagedFiles {
 public:
  explicit StagedFiles(std::filesystem::path root);
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  const std::filesystem::path& root() const { return root_; }
  // Stages text as root/name (name relative, may contain folders). Throws OutputError.
  void write(const std::string& name, const std::string& text);
  // Renames every staged file into place. Throws OutputError.
  void commit();

 private:
  void create_folders(const std::filesystem::path& dir);
  std::filesystem::path root_;
  std::vector<std::unique_ptr<StagedFile>> files_;
  std::vector<std::filesystem::path> created_;  // folders this object made, outermost first
  bool committed_{false};
};

// Files into a folder others may write into too (the shards of a split run; dir created if
// missing), each renamed into place when all are complete: refuse_existing_outputs, then
// StagedFiles. A result folder of its own is an OutputFolder.
void write_output_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& name_and_text, bool force);

// One file (--save-mjcf FILE): refused if it exists unless force, staged and renamed into
// place. Its folder must exist.
void write_output_file(const std::filesystem::path& path, const std::string& text, bool force);

}  // namespace mrms
