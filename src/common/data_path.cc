#include "src/common/data_path.h"

#include <cstdlib>
#include <system_error>

#include "src/common/errors.h"

namespace mrms {

namespace fs = std::filesystem;

fs::path installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  // PREFIX/bin/tool -> PREFIX/share/mrm_suite (lexically: bin may itself be a link)
  return (exe.parent_path().parent_path() / "share" / "mrm_suite").lexically_normal();
}

fs::path data_dir() {
  if (const char* env = std::getenv("MRMS_DATA_DIR"); env && *env) return fs::path(env);
  const fs::path installed = installed_data_dir();
  std::error_code ec;
  // the folder counts when it holds the models (experiments alone do not make a robot)
  if (!installed.empty() && fs::is_directory(installed / "models", ec)) return installed;
  throw InputError("shipped data not found: expected models/ and experiments/ in " +
                   (installed.empty() ? std::string("PREFIX/share/mrm_suite") : installed.string()) +
                   "; set MRMS_DATA_DIR to the folder that holds them");
}

fs::path data_file(const std::string& relative) {
  // links resolved: in the build tree the file is named by its source path, as results and
  // messages name it (the same bytes as before the build tree's share folder existed)
  std::error_code ec;
  const fs::path p = data_dir() / relative;
  const fs::path resolved = fs::weakly_canonical(p, ec);
  return ec ? p : resolved;
}

std::string default_experiment_path() { return data_file("experiments/table1.yaml").string(); }

}  // namespace mrms
