#include "src/common/staged_output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <system_error>

#include "src/common/errors.h"

namespace mrms {
namespace fs = std::filesystem;

namespace {

fs::path parent_of(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

void check_parent(const fs::path& target) {
  if (target.empty() || !target.has_filename())
    throw OutputError("output path: expected a file or folder name, got '" + target.string() + "'");
  const fs::path dir = parent_of(target);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError("output folder '" + dir.string() + "' does not exist");
}

std::vector<char> c_pattern(const std::string& pattern) {
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  return name;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw OutputError("cannot write '" + path.string() + "'");
}

}  // namespace

std::string partial_prefix(const fs::path& target) {
  // appended piecewise: GCC 12 warns falsely (-Wrestrict) about "." + std::string
  std::string name(1, '.');
  name += target.filename().string();
  name += ".partial-";
  name += std::to_string(::getpid());
  name += '-';
  return name;
}

StagedFile::StagedFile(const fs::path& target, const std::string& suffix) : target_(target) {
  check_parent(target);
  std::vector<char> name = c_pattern((parent_of(target) / (partial_prefix(target) + "XXXXXX" + suffix)).string());
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) {
    throw OutputError("cannot create a file in '" + parent_of(target).string() + "' for '" + target.string() +
                      "': " + std::strerror(errno));
  }
  // mkstemps makes the file private (0600); a finished output should be readable as usual
  ::fchmod(fd, 0644);
  ::close(fd);
  partial_ = fs::path(name.data());
}

StagedFile::~StagedFile() { discard(); }

void StagedFile::write(const std::string& text) const { write_text(partial_, text); }

void StagedFile::commit() {
  if (!pending_) throw OutputError("'" + target_.string() + "' was already committed or discarded");
  std::error_code ec;
  fs::rename(partial_, target_, ec);
  if (ec) {
    const std::string reason = ec.message();
    discard();
    throw OutputError("cannot move the finished file to '" + target_.string() + "': " + reason);
  }
  pending_ = false;
}

void StagedFile::discard() {
  if (pending_) {
    std::error_code ec;
    fs::remove(partial_, ec);
    pending_ = false;
  }
}

StagedFolder::StagedFolder(const fs::path& target) : target_(target) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  check_parent(target_);
  std::vector<char> name = c_pattern((parent_of(target_) / (partial_prefix(target_) + "XXXXXX")).string());
  if (!::mkdtemp(name.data())) {
    throw OutputError("cannot create a folder in '" + parent_of(target_).string() + "' for '" + target_.string() +
                      "': " + std::strerror(errno));
  }
  ::chmod(name.data(), 0755);  // mkdtemp makes it private (0700)
  partial_ = fs::path(name.data());
}

StagedFolder::~StagedFolder() {
  if (pending_) {
    std::error_code ec;
    fs::remove_all(partial_, ec);
  }
}

void StagedFolder::write(const std::string& name, const std::string& text) const { write_text(file(name), text); }

void StagedFolder::commit() {
  if (!pending_) throw OutputError("'" + target_.string() + "' was already committed");
  std::error_code ec;
  if (fs::exists(target_, ec)) fs::remove_all(target_, ec);
  if (!ec) fs::rename(partial_, target_, ec);
  if (ec) throw OutputError("cannot move the finished folder to '" + target_.string() + "': " + ec.message());
  pending_ = false;
}

void write_text_file_atomically(const fs::path& path, const std::string& text) {
  StagedFile f(path);
  f.write(text);
  f.commit();
}

void refuse_existing_outputs(const fs::path& dir, const std::vector<std::string>& names, bool force) {
  if (force) return;
  for (const auto& n : names) {
    std::error_code ec;
    if (fs::exists(dir / n, ec))
      throw InputError("output file '" + (dir / n).string() + "' exists; use --force to overwrite or choose --out");
  }
}

void refuse_replacing_folder(const fs::path& target_in, bool force, const std::string& marker) {
  const fs::path target = target_in.filename().empty() ? target_in.parent_path() : target_in;
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  if (!force) throw InputError("output '" + target.string() + "' exists; use --force to replace it or choose --out");
  if (!fs::is_directory(target, ec) || (!fs::is_empty(target, ec) && !fs::exists(target / marker, ec))) {
    throw InputError("output '" + target.string() + "' exists and is not a previous result (no " + marker +
                     "); not replacing it");
  }
}

StagedFiles::StagedFiles(fs::path root) : root_(std::move(root)) {}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  files_.clear();  // removes the partials
  std::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);  // only if empty
}

void StagedFiles::create_folders(const fs::path& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (!p.has_parent_path() || p.parent_path() == p) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      throw OutputError("cannot create output folder '" + it->string() + "': " + ec.message());
    created_.push_back(*it);
  }
}

void StagedFiles::write(const std::string& name, const std::string& text) {
  if (committed_) throw OutputError("'" + (root_ / name).string() + "': the files were already committed");
  const fs::path target = root_ / name;
  create_folders(target.parent_path());
  files_.push_back(std::make_unique<StagedFile>(target));
  files_.back()->write(text);
}

void StagedFiles::commit() {
  if (committed_) throw OutputError("'" + root_.string() + "': the files were already committed");
  for (auto& f : files_) f->commit();
  committed_ = true;
}

void write_output_files(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files, bool force) {
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.first);
  refuse_existing_outputs(dir, names, force);
  StagedFiles staged(dir);
  for (const auto& [name, text] : files) staged.write(name, text);
  staged.commit();
}

}  // namespace mrms
