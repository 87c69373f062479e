#pragma once
// The suite's version, fixed when it is built (src/common/write_build_info.cmake), not
// looked up at run time: the tools name what they are, wherever they were copied to.

namespace mrms {

// The project version, e.g. "0.1.0".
const char* suite_version_number();
// The version and `git describe --always --dirty` of the sources at build time, e.g.
// "0.1.0 (git 6fd62fa-dirty)", or "0.1.0 (git: not available)" when built without git or
// outside a repository.
const char* suite_version();

}  // namespace mrms
