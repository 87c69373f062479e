#pragma once
// Reading a file a user named: a missing file, a directory or an unreadable file is an
// InputError naming the path and the file's role, never an empty read.

#include <cstddef>
#include <filesystem>
#include <string>

namespace mrms {

// Largest file read_text_file accepts by default: far above any robot description or
// experiment file, and a bound on what an endless source (/dev/zero, a pipe) can make us read.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;

// The whole content of the file at path (a regular file or a pipe, e.g. a URDF produced by
// xacro on the fly). `what` names its role in messages ("experiment file", "robot URDF").
// Throws InputError for a missing, unreadable or directory path, and for content larger
// than max_bytes.
std::string read_text_file(const std::filesystem::path& path, const std::string& what,
                           std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace mrms
