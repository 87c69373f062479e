#include "sim/workspace/output_dir.h"

#include "src/common/errors.h"

namespace mrms::workspace {
namespace fs = std::filesystem;

namespace {
void check_parent(const fs::path& target) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent)) throw InputError("output folder '" + parent.string() + "' does not exist");
}
}  // namespace

StagedDirectory::StagedDirectory(const fs::path& target_in, bool force, const std::string& marker) {
  fs::path target = target_in;
  if (target.filename().empty()) target = target.parent_path();
  if (fs::exists(target)) {
    if (!force) throw InputError("output '" + target.string() + "' exists (pass --force to replace it)");
    if (!fs::is_directory(target) || (!fs::is_empty(target) && !fs::exists(target / marker))) {
      throw InputError("output '" + target.string() + "' exists and is not a previous result (no " + marker +
                       "); not replacing it");
    }
  }
  check_parent(target);
  staging_ = std::make_unique<StagedFolder>(target);
}

void write_file_atomically(const fs::path& path, const std::string& text, bool force) {
  if (fs::exists(path) && !force) throw InputError("output '" + path.string() + "' exists (pass --force to replace it)");
  check_parent(path);
  write_text_file_atomically(path, text);
}

}  // namespace mrms::workspace
