#include "src/common/text_file.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "src/common/errors.h"

namespace mrms {

std::string read_text_file(const std::filesystem::path& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError("cannot read " + what + " '" + path.string() + "' (missing or unreadable)");
  // an ifstream opens a directory without error and reads nothing: refuse it by name
  if (fs::is_directory(st)) throw InputError(what + " '" + path.string() + "' is a directory; expected a file");
  if (!fs::is_regular_file(st)) throw InputError(what + " '" + path.string() + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + what + " '" + path.string() + "' (missing or unreadable)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError("cannot read " + what + " '" + path.string() + "' (read error)");
  return s.str();
}

}  // namespace mrms
