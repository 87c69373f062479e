#pragma once
// manifest.json of a result folder: what ran (tool, versions, host, time, command line:
// the only result file that holds them) and the folder's record, every other file with its
// size. A tool writes it last into its staging folder (src/common/staged_output.h's
// OutputFolder) before the commit, so a folder under its final name always carries one that
// matches it. Readers of result files check against it: a folder made partly (by a
// version that committed file by file, a copy cut short, files deleted by hand) cannot pass
// for a finished one.

#include <filesystem>
#include <string>
#include <vector>

#include "src/common/staged_output.h"

namespace mrms::io {

inline constexpr const char* kManifestName = "manifest.json";

// What ran: the run-specific fields of the manifest.
struct RunRecord {
  std::string tool;        // "collide", "mrm", "cube"
  std::string version;     // the suite's (build_info.h)
  std::string mujoco;      // mj_versionString()
  std::string host;
  std::string time_utc;    // "2026-12-13T07:28:00Z"
  std::string command;     // the command line, arguments joined by spaces
  double wall_time_s{0.0};
};

// The manifest's text: the run's fields, then "files": [{"name", "bytes"}, ...] in the
// order given (manifest.json itself is not listed).
std::string result_manifest_json(const RunRecord& run, const std::vector<FolderEntry>& files);

// Throws InputError unless dir is a complete result folder: manifest.json present and
// readable, listing its files, each present as a regular file of the listed size. The
// message names the folder, what is missing or differs, and says to run the command again.
void check_result_folder(const std::filesystem::path& dir);

// A file a tool reads from a result folder (what: its role in messages, e.g. "minima
// database"): its folder must pass check_result_folder and list it. Throws InputError.
void check_result_file(const std::filesystem::path& file, const std::string& what);

}  // namespace mrms::io
