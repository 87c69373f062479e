#pragma once
// An output directory written completely or not at all: files go into a hidden partial
// folder next to the target (src/common/staged_output.h), which replaces the target only
// on commit().

#include <filesystem>
#include <memory>
#include <string>

#include "src/common/staged_output.h"

namespace mrms::workspace {

class StagedDirectory {
 public:
  // Throws InputError if the target exists and force is false, or if it exists and does
  // not look like a previous result of this tool (no file named `marker` in it) - so
  // --force never deletes an unrelated directory.
  StagedDirectory(const std::filesystem::path& target, bool force, const std::string& marker);
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Path of a file inside the staging directory.
  std::filesystem::path file(const std::string& name) const { return staging_->file(name); }
  // Writes a text file into the staging directory (throws OutputError).
  void write(const std::string& name, const std::string& text) const { staging_->write(name, text); }
  // Replaces the target with the staging directory.
  void commit() { staging_->commit(); }

 private:
  std::unique_ptr<StagedFolder> staging_;
};

// Writes text to path through a partial file and a rename; refuses (InputError) to
// replace an existing file unless force.
void write_file_atomically(const std::filesystem::path& path, const std::string& text, bool force);

}  // namespace mrms::workspace
