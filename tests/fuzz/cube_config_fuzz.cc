// Fuzz target: the cube config parser (sim/workspace/cube_config, `cube --config`) and
// what the sweep derives from an accepted config without running it: the JSON line the
// result files record (and `cube merge` reads back), the struck body and the grid.
#include "sim/workspace/cube_config.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/temp_file.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  const std::string path = write_temp_file("cube.yaml", input);
  const workspace::CubeConfig c = workspace::load_cube_config(path);
  const workspace::CubeConfig back = workspace::cube_config_from_json_line(workspace::to_json_line(c));
  (void)back;
  (void)workspace::struck_body(c);
  const int n = workspace::grid_size(c);
  (void)workspace::grid_point_W(c, 0);
  (void)workspace::grid_point_W(c, n - 1);
  (void)workspace::tool_orientation_W(c.tool_yaw_rad);
  return true;
}

}  // namespace mrms::fuzz
