#ifndef MRMS_SIM_RENDER_STAGED_FILE_H_
#define MRMS_SIM_RENDER_STAGED_FILE_H_

// Writing an output file through a hidden temporary next to it, renamed into place only
// when complete, so a failure never leaves a truncated file or a half-overwritten old one.

#include <filesystem>
#include <string>

namespace mrms::render {

// Reserves ".<name>.partial-XXXXXX<suffix>" in the target's directory (created empty,
// mode 0644). commit() renames it onto the target; otherwise the destructor removes it.
class StagedFile {
 public:
  // suffix is kept at the end of the temporary name (e.g. ".mp4" for tools that look at
  // extensions). Throws std::invalid_argument for a path without a file name and
  // std::runtime_error if the directory is not writable.
  explicit StagedFile(const std::filesystem::path& target, const std::string& suffix = "");
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  // Where to write the data until commit().
  const std::filesystem::path& partial() const { return partial_; }
  const std::filesystem::path& target() const { return target_; }

  // Atomically replaces the target with the partial file. Throws std::runtime_error.
  void commit();

  // Removes the partial file now (idempotent).
  void discard();

 private:
  std::filesystem::path target_;
  std::filesystem::path partial_;
  bool pending_{true};
};

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_STAGED_FILE_H_
