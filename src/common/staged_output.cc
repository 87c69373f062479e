#include "src/common/staged_output.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

void check_no_nul(const fs::path& p, const char* what) {
  if (p.native().find('\0') != std::string::npos)
    throw InputError(std::string(what) + ": expected a path without NUL bytes, got '" + p.string().c_str() + "...'");
}

std::vector<char> c_pattern(const std::string& pattern) {
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  return name;
}

std::string hidden_name(const fs::path& target, const char* kind) {
  // appended piecewise: GCC 12 warns falsely (-Wrestrict) about "." + std::string
  std::string name(1, '.');
  name += target.filename().string();
  name += kind;
  name += std::to_string(::getpid());
  name += '-';
  return name;
}

// A hidden folder beside target named prefix + "XXXXXX", mode 0755 (mkdtemp makes it 0700).
fs::path make_hidden_folder(const fs::path& target, const std::string& prefix) {
  std::vector<char> name = c_pattern((parent_of(target) / (prefix + "XXXXXX")).string());
  if (!::mkdtemp(name.data())) {
    throw OutputError("cannot create a folder in '" + parent_of(target).string() + "' for '" + target.string() +
                      "': " + io_error_reason(errno));
  }
  ::chmod(name.data(), 0755);
  return fs::path(name.data());
}

// fsync of one path (a file or a folder). Throws OutputError naming shown.
void sync_path(const fs::path& p, bool folder, const fs::path& shown) {
  const int fd = ::open(p.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw OutputError("cannot open '" + shown.string() + "' to make it durable: " + io_error_reason(errno));
  // delayed allocation may report a full disk only now
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0 && e != EINVAL) throw OutputError("cannot write '" + shown.string() + "': " + io_error_reason(e));
}

// Every file and folder below root made durable, the folders after their content.
void sync_tree(const fs::path& root, const fs::path& shown_root) {
  std::error_code ec;
  std::vector<fs::path> folders{root};
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), root);
    if (it->is_directory(ec)) {
      folders.push_back(it->path());
    } else if (it->is_regular_file(ec)) {
      sync_path(it->path(), false, shown_root / rel);
    }
  }
  if (ec) throw OutputError("cannot list '" + shown_root.string() + "': " + io_error_reason(ec.value()));
  for (auto f = folders.rbegin(); f != folders.rend(); ++f) sync_path(*f, true, shown_root / fs::relative(*f, root));
}

// Removes a tree with unlinkat and rmdir below a descriptor of its folder (no path of the
// tree is resolved twice). Errors are ignored: it removes what it can.
void remove_tree_at(int dirfd) {
  DIR* d = ::fdopendir(dirfd);
  if (!d) {
    ::close(dirfd);
    return;
  }
  std::vector<std::pair<std::string, bool>> names;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    bool is_dir = e->d_type == DT_DIR;
    if (e->d_type == DT_UNKNOWN) {
      struct stat st;
      is_dir = ::fstatat(dirfd, n.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode);
    }
    names.emplace_back(n, is_dir);
  }
  for (const auto& [n, is_dir] : names) {
    if (is_dir) {
      const int sub = ::openat(dirfd, n.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (sub >= 0) remove_tree_at(sub);
      ::unlinkat(dirfd, n.c_str(), AT_REMOVEDIR);
    } else {
      ::unlinkat(dirfd, n.c_str(), 0);
    }
  }
  ::closedir(d);  // closes dirfd
}

void remove_tree(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) remove_tree_at(fd);
  ::rmdir(p.c_str());
}

// "results/I/" -> "results/I"; '.', '..', '/' and empty names refused
fs::path folder_path(const fs::path& target) {
  fs::path p = target;
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  const std::string name = p.filename().string();
  if (p.empty() || name.empty() || name == "." || name == ".." || p.lexically_normal().filename().empty()) {
    throw InputError("output folder: expected the name of a folder to create (or to replace with --force), got '" +
                     target.string() + "'");
  }
  return p;
}

bool replaceable(const fs::path& target, const std::vector<std::string>& markers) {
  std::error_code ec;
  if (fs::is_empty(target, ec) && !ec) return true;
  for (const auto& m : markers)
    if (fs::exists(target / m, ec)) return true;
  return false;
}

std::string marker_list(const std::vector<std::string>& markers) {
  std::string s;
  for (const auto& m : markers) s += (s.empty() ? "" : " or ") + m;
  return s;
}

// What may be replaced at path (named target in messages): nothing there, an empty folder,
// or with force a folder holding one of markers. InputError otherwise.
void check_replaceable(const fs::path& target, const fs::path& path, bool force, const std::vector<std::string>& markers) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st))
    throw InputError("output '" + target.string() + "' is a symbolic link; give the folder it points to");
  if (!fs::is_directory(st)) throw InputError("output '" + target.string() + "' exists and is not a folder; not replacing it");
  if (fs::is_empty(path, ec) && !ec) return;
  if (!force) throw InputError("output '" + target.string() + "' exists; use --force to replace it or choose --out");
  if (!replaceable(path, markers))
    throw InputError("output '" + target.string() + "' exists and is not a previous result (no " + marker_list(markers) +
                     "); not replacing it");
}

}  // namespace

std::string io_error_reason(int e) {
  if (e == ENOSPC) return "disk full";
  if (e == EDQUOT) return "disk quota exceeded";
  return std::strerror(e);
}

std::string disk_full_note(const fs::path& path) {
  struct statvfs st;
  if (::statvfs(path.c_str(), &st) != 0 || st.f_bavail > 0) return "";
  return "; disk full: no space left on the device of '" + path.string() + "'";
}

std::string partial_prefix(const fs::path& target) { return hidden_name(target, ".partial-"); }

namespace {

// write_text without the message: 0 or the errno of the failure
int write_text_errno(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;  // a write of 0 bytes to a regular file: no space
      ::close(fd);
      return e;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return ::close(fd) == 0 ? 0 : errno;
}

}  // namespace

void write_text(const fs::path& path, const std::string& text) {
  if (const int e = write_text_errno(path, text))
    throw OutputError("cannot write '" + path.string() + "': " + io_error_reason(e));
}

StagedFile::StagedFile(const fs::path& target, const std::string& suffix) : target_(target) {
  check_no_nul(target, "output file");
  check_parent(target);
  std::vector<char> name = c_pattern((parent_of(target) / (partial_prefix(target) + "XXXXXX" + suffix)).string());
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) {
    throw OutputError("cannot create a file in '" + parent_of(target).string() + "' for '" + target.string() +
                      "': " + io_error_reason(errno));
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
  if (::rename(partial_.c_str(), target_.c_str()) != 0) {
    const std::string reason = io_error_reason(errno);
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

void write_text_file_atomically(const fs::path& path, const std::string& text) {
  StagedFile f(path);
  f.write(text);
  f.commit();
}

// ---- OutputFolder ----------------------------------------------------------------------

OutputFolder::OutputFolder(const fs::path& target, bool force, std::vector<std::string> markers)
    : target_(target), markers_(std::move(markers)), force_(force) {
  check_no_nul(target, "output folder");
  path_ = folder_path(target);
  std::error_code ec;
  // the parents, created as needed (a run that commits nothing removes them again)
  std::vector<fs::path> missing;
  for (fs::path p = parent_of(path_); !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (!p.has_parent_path() || p.parent_path() == p) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      throw OutputError("cannot create output folder '" + it->string() + "': " + io_error_reason(ec.value()));
    created_.push_back(*it);
  }
  try {
    if (!fs::is_directory(parent_of(path_), ec))
      throw OutputError("output folder '" + parent_of(path_).string() + "' is not a folder");
    lock_ = std::make_unique<FolderLock>(path_);
    check_replaceable(target_, path_, force_, markers_);
    // every writer of this folder holds the lock: hidden leftovers are from killed runs
    const std::string partial = "." + path_.filename().string() + ".partial-";
    const std::string old = "." + path_.filename().string() + ".old-";
    for (const auto& e : fs::directory_iterator(parent_of(path_), ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(partial, 0) == 0 || n.rfind(old, 0) == 0) {
        if (e.is_directory(ec)) remove_tree(e.path());
        else fs::remove(e.path(), ec);
      }
    }
    staging_ = make_hidden_folder(path_, partial_prefix(path_));
  } catch (...) {
    lock_.reset();
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  if (!staging_.empty()) remove_tree(staging_);
  lock_.reset();
  std::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);  // only if empty
}

void OutputFolder::write(const std::string& relative, const std::string& text) const {
  const fs::path p = staging_ / relative;
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  if (const int e = write_text_errno(p, text))
    throw OutputError("cannot write '" + (path_ / relative).string() + "' (staged in '" + staging_.string() +
                      "'): " + io_error_reason(e));
}

std::vector<FolderEntry> OutputFolder::entries() const {
  std::vector<FolderEntry> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(staging_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    out.push_back({fs::relative(it->path(), staging_).generic_string(), it->file_size(ec)});
  }
  if (ec) throw OutputError("cannot list '" + staging_.string() + "': " + io_error_reason(ec.value()));
  std::sort(out.begin(), out.end(), [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; });
  return out;
}

void OutputFolder::stop_at(const char* step) const {
  if (!std::getenv(kStopAtCommitStepsEnv)) return;
  std::fprintf(stderr, "commit step %s\n", step);
  std::fflush(stderr);
  ::raise(SIGSTOP);
}

void OutputFolder::commit() {
  if (committed_) throw OutputError("'" + target_.string() + "' was already committed");
  stop_at("staged");
  sync_tree(staging_, path_);
  stop_at("synced");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path_, ec);
  fs::path old;  // the previous result after the move, to delete
  if (fs::exists(st)) {
    // the lock keeps our writers out, not every program: check again what is replaced
    try {
      check_replaceable(target_, path_, force_, markers_);
    } catch (const InputError& e) {
      throw OutputError(std::string(e.what()) + " (it changed while this run was writing)");
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
      old = staging_;
    } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
      // no atomic exchange here (e.g. NFS): old aside, new in; a kill between the two leaves
      // the old result under its hidden .old- name, which the next writer removes
      const fs::path aside = make_hidden_folder(path_, hidden_name(path_, ".old-"));
      if (::rename(path_.c_str(), aside.c_str()) != 0) {
        const std::string reason = io_error_reason(errno);
        ::rmdir(aside.c_str());
        throw OutputError("cannot move the old '" + target_.string() + "' aside: " + reason);
      }
      stop_at("old_aside");
      if (::rename(staging_.c_str(), path_.c_str()) != 0) {
        const std::string reason = io_error_reason(errno);
        ::rename(aside.c_str(), path_.c_str());
        throw OutputError("cannot move the finished folder to '" + target_.string() + "': " + reason);
      }
      old = aside;
    } else {
      throw OutputError("cannot move the finished folder to '" + target_.string() + "': " + io_error_reason(errno));
    }
  } else {
    // never over something that appeared meanwhile
    int rc = ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_NOREPLACE);
    int e = rc == 0 ? 0 : errno;
    if (e == EINVAL || e == ENOSYS || e == ENOTSUP) {
      // no RENAME_NOREPLACE here: rename(2) replaces an empty folder, never a full one
      e = fs::exists(fs::symlink_status(path_, ec)) ? EEXIST : ::rename(staging_.c_str(), path_.c_str()) == 0 ? 0 : errno;
    }
    if (e != 0) {
      throw OutputError("cannot move the finished folder to '" + target_.string() + "': " +
                        (e == EEXIST ? std::string("it was created meanwhile by another program") : io_error_reason(e)));
    }
  }
  committed_ = true;
  // the rename durable too (best effort: the result is in place whatever this returns)
  if (const int fd = ::open(parent_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  stop_at("replaced");
  if (!old.empty()) remove_tree(old);
  stop_at("old_removed");
  lock_.reset();
  stop_at("unlocked");
}

// ---- files into folders ----------------------------------------------------------------

void refuse_existing_outputs(const fs::path& dir, const std::vector<std::string>& names, bool force) {
  if (force) return;
  for (const auto& n : names) {
    std::error_code ec;
    if (fs::exists(dir / n, ec))
      throw InputError("output file '" + (dir / n).string() + "' exists; use --force to overwrite or choose --out");
  }
}

void refuse_replacing_folder(const fs::path& target, bool force, const std::vector<std::string>& markers) {
  check_replaceable(target, folder_path(target), force, markers);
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
      throw OutputError("cannot create output folder '" + it->string() + "': " + io_error_reason(ec.value()));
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

void write_output_file(const fs::path& path, const std::string& text, bool force) {
  check_no_nul(path, "output file");
  std::error_code ec;
  if (!force && fs::exists(fs::symlink_status(path, ec)))
    throw InputError("output file '" + path.string() + "' exists; use --force to overwrite it");
  if (fs::is_directory(path, ec)) throw InputError("output file '" + path.string() + "' is a folder; expected a file name");
  write_text_file_atomically(path, text);
}

}  // namespace mrms
