#pragma once
// Output written completely or not at all, for every tool: a file or a folder is staged
// under a hidden, clearly named partial path next to its target and renamed into place
// only when complete. A failed run removes its partials (the destructors), so the output
// folder is left as it was found.
//
// Partial names: ".<target name>.partial-<pid>-XXXXXX[suffix]". A run killed with SIGKILL
// (or by a MuJoCo error, which cannot unwind) leaves at most such a hidden partial, never a
// file under the target's name that looks complete. Stale partials are not removed by
// later runs: on a folder shared by several hosts (sharded sweeps) a pid does not tell
// whether their writer is still alive. They are safe to delete by hand when no run is
// writing, and shell globs such as shard-*-of-16.csv do not match them.
//
// Failures of the file system throw OutputError naming the path.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mrms {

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

// A folder staged as a whole: files are written into a partial folder next to target,
// which replaces target on commit().
class StagedFolder {
 public:
  // Throws OutputError if the parent folder does not exist or is not writable.
  explicit StagedFolder(const std::filesystem::path& target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& partial() const { return partial_; }
  // Path of a file inside the partial folder.
  std::filesystem::path file(const std::string& name) const { return partial_ / name; }
  // Writes a text file into the partial folder. Throws OutputError.
  void write(const std::string& name, const std::string& text) const;
  // Replaces target (removed first if it exists) with the partial folder. Throws OutputError.
  void commit();

 private:
  std::filesystem::path target_, partial_;
  bool pending_{true};
};

// Writes text to path through a partial file and a rename. Throws OutputError.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);

// Writes several files into dir (created if missing): every file is staged first, and only
// when all are complete are they renamed into place; on any failure the partials, and dir
// if this call created it, are removed. Throws OutputError.
void write_files_atomically(const std::filesystem::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& name_and_text);

}  // namespace mrms
