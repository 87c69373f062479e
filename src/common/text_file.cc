#include "src/common/text_file.h"

#include <fstream>
#include <system_error>

#include "src/common/errors.h"

namespace mrms {

std::string read_text_file(const std::filesystem::path& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string named = what + " '" + path.string() + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError("cannot read " + named + " (missing or unreadable)");
  // an ifstream opens a directory without error and reads nothing: refuse it by name
  if (fs::is_directory(st)) throw InputError(named + " is a directory; expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + named + " (missing or unreadable)");
  // read in chunks up to the bound: the source may be a pipe or a device without a size
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(named + " is larger than " + std::to_string(max_bytes >> 20) + " MiB; expected a text file");
  }
  if (in.bad()) throw InputError("cannot read " + named + " (read error)");
  return text;
}

}  // namespace mrms
