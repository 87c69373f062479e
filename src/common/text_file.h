#pragma once
// Reading a file a user named: a missing file, a directory or an unreadable file is an
// InputError naming the path and the file's role, never an empty read.

#include <filesystem>
#include <string>

namespace mrms {

// The whole content of the regular file at path. `what` names its role in messages
// ("experiment file", "minima database"). Throws InputError.
std::string read_text_file(const std::filesystem::path& path, const std::string& what);

}  // namespace mrms
