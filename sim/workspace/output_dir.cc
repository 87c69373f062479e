#include "sim/workspace/output_dir.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "src/common/errors.h"

namespace mrms::workspace {
namespace fs = std::filesystem;

namespace {
// ".NAME.partial-PID" (built by appending: GCC 12 warns falsely on "." + std::string, PR 105329)
std::string hidden_partial_name(const fs::path& target) {
  std::string name(1, '.');
  name += target.filename().string();
  name += ".partial-";
  name += std::to_string(::getpid());
  return name;
}
}  // namespace

StagedDirectory::StagedDirectory(const fs::path& target, bool force, const std::string& marker)
    : target_(target), force_(force) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  if (fs::exists(target_)) {
    if (!force) throw InputError("output '" + target_.string() + "' exists (pass --force to replace it)");
    if (!fs::is_directory(target_) || (!fs::is_empty(target_) && !fs::exists(target_ / marker))) {
      throw InputError("output '" + target_.string() + "' exists and is not a previous result (no " + marker +
                       "); not replacing it");
    }
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(parent)) throw InputError("output folder '" + parent.string() + "' does not exist");
  staging_ = parent / hidden_partial_name(target_);
  fs::remove_all(staging_);
  std::error_code ec;
  fs::create_directory(staging_, ec);
  if (ec) throw InputError("cannot create '" + staging_.string() + "': " + ec.message());
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void StagedDirectory::write(const std::string& name, const std::string& text) const {
  std::ofstream out(file(name), std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file(name).string());
}

void StagedDirectory::commit() {
  if (fs::exists(target_)) fs::remove_all(target_);
  fs::rename(staging_, target_);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& text, bool force) {
  if (fs::exists(path) && !force) throw InputError("output '" + path.string() + "' exists (pass --force to replace it)");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent)) throw InputError("output folder '" + parent.string() + "' does not exist");
  const fs::path tmp = parent / hidden_partial_name(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  fs::rename(tmp, path);
}

}  // namespace mrms::workspace
