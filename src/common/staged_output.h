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
// Failures of the file system throw OutputError naming the path; an output that exists and
// may not be replaced (no --force) is an InputError naming it, raised before any work.

#include <filesystem>
#include <memory>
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

// Refuses to replace existing outputs unless force: InputError naming the first file of
// dir/names that exists ("... exists; use --force to overwrite or choose --out"). Tools call
// it before the work starts, and write_output_files again when the files are written.
void refuse_existing_outputs(const std::filesystem::path& dir, const std::vector<std::string>& names, bool force);

// Refuses to replace the output folder target unless force, and even with force unless it
// is empty or holds `marker` (a file every result of the tool has), so that --force never
// deletes an unrelated folder. InputError naming the folder.
void refuse_replacing_folder(const std::filesystem::path& target, bool force, const std::string& marker);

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

// All files or none into dir (created if missing): refuse_existing_outputs, then StagedFiles.
void write_output_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& name_and_text, bool force);

}  // namespace mrms
