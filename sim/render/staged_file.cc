#include "sim/render/staged_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace mrms::render {

StagedFile::StagedFile(const std::filesystem::path& target, const std::string& suffix)
    : target_(target) {
  if (target.empty() || !target.has_filename()) {
    throw std::invalid_argument("output path: expected a file path, got '" + target.string() + "'");
  }
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  // appended piecewise: GCC 12 warns falsely (-Wrestrict) about "." + std::string
  std::string hidden_name = ".";
  hidden_name += target.filename().string();
  hidden_name += ".partial-XXXXXX";
  hidden_name += suffix;
  const std::string pattern = (dir / hidden_name).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) {
    throw std::runtime_error("cannot create a file in '" + dir.string() + "' for " +
                             target.string() + ": " + std::strerror(errno));
  }
  // mkstemps makes the file private (0600); a finished output should be readable as usual
  ::fchmod(fd, 0644);
  ::close(fd);
  partial_ = std::filesystem::path(name.data());
}

StagedFile::~StagedFile() {
  discard();
}

void StagedFile::commit() {
  if (!pending_) {
    throw std::runtime_error("StagedFile: " + target_.string() + " was already committed or discarded");
  }
  std::error_code ec;
  std::filesystem::rename(partial_, target_, ec);
  if (ec) {
    const std::string reason = ec.message();
    discard();
    throw std::runtime_error("cannot move the finished file to " + target_.string() + ": " + reason);
  }
  pending_ = false;
}

void StagedFile::discard() {
  if (pending_) {
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    pending_ = false;
  }
}

}  // namespace mrms::render
