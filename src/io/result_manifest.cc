#include "src/io/result_manifest.h"

#include <nlohmann/json.hpp>
#include <system_error>

#include "src/common/errors.h"
#include "src/common/text_file.h"

namespace mrms::io {
namespace fs = std::filesystem;

namespace {

// manifest.json is a few kB even for thousands of files
constexpr std::size_t kMaxManifestBytes = std::size_t{16} << 20;

[[noreturn]] void incomplete(const fs::path& dir, const std::string& why) {
  throw InputError("'" + dir.string() + "' is not a complete result folder: " + why +
                   "; a folder written partly cannot be told from a finished one: run the command that makes it again");
}

// The listed files of dir's manifest: name -> bytes.
std::vector<std::pair<std::string, std::uintmax_t>> listed_files(const fs::path& dir) {
  const fs::path m = dir / kManifestName;
  std::error_code ec;
  if (!fs::is_regular_file(m, ec)) incomplete(dir, std::string("it has no ") + kManifestName);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(m, "result manifest", kMaxManifestBytes));
  } catch (const nlohmann::json::exception& e) {
    incomplete(dir, std::string(kManifestName) + " is not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("files") || !j["files"].is_array())
    incomplete(dir, std::string(kManifestName) + " lists no files (written by a version that committed file by file)");
  std::vector<std::pair<std::string, std::uintmax_t>> out;
  for (const auto& f : j["files"]) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string() || !f.contains("bytes") ||
        !f["bytes"].is_number_unsigned())
      incomplete(dir, std::string(kManifestName) + ": expected files of {name, bytes}");
    out.emplace_back(f["name"].get<std::string>(), f["bytes"].get<std::uintmax_t>());
  }
  return out;
}

}  // namespace

std::string result_manifest_json(const RunRecord& run, const std::vector<FolderEntry>& files) {
  nlohmann::ordered_json j = {{"tool", run.tool},         {"version", run.version}, {"mujoco", run.mujoco},
                              {"host", run.host},         {"time_utc", run.time_utc}, {"command", run.command},
                              {"wall_time_s", run.wall_time_s}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const FolderEntry& f : files)
    if (f.name != kManifestName) list.push_back({{"name", f.name}, {"bytes", f.bytes}});
  j["files"] = list;
  return j.dump(2) + "\n";
}

void check_result_folder(const fs::path& dir) {
  for (const auto& [name, bytes] : listed_files(dir)) {
    const fs::path p = dir / name;
    std::error_code ec;
    if (name.empty() || fs::path(name).is_absolute() || name.find("..") != std::string::npos)
      incomplete(dir, std::string(kManifestName) + " lists '" + name + "', not a file of the folder");
    if (!fs::is_regular_file(p, ec)) incomplete(dir, "'" + name + "' is missing");
    const std::uintmax_t size = fs::file_size(p, ec);
    if (ec || size != bytes)
      incomplete(dir, "'" + name + "' has " + std::to_string(size) + " bytes, " + kManifestName + " says " +
                          std::to_string(bytes));
  }
}

void check_result_file(const fs::path& file, const std::string& what) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  try {
    check_result_folder(dir);
  } catch (const InputError& e) {
    throw InputError(what + " '" + file.string() + "': " + e.what());
  }
  const std::string name = file.filename().string();
  for (const auto& [listed, bytes] : listed_files(dir))
    if (listed == name) return;
  throw InputError(what + " '" + file.string() + "': not listed in its folder's " + kManifestName +
                   ": not a file of that result");
}

}  // namespace mrms::io
