#ifndef MRMS_SIM_RENDER_STAGED_FILE_H_
#define MRMS_SIM_RENDER_STAGED_FILE_H_

// Writing an output file through a hidden partial file next to it, renamed into place only
// when complete: the suite's one staging mechanism (src/common/staged_output.h), under the
// name the render layer has always used.

#include "src/common/staged_output.h"

namespace mrms::render {

using mrms::StagedFile;

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_STAGED_FILE_H_
