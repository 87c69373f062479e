#ifndef MRMS_SIM_RENDER_PNG_WRITER_H_
#define MRMS_SIM_RENDER_PNG_WRITER_H_

// Saving an Image as an 8-bit RGB PNG file (libpng).

#include <filesystem>

#include "sim/render/image.h"

namespace mrms::render {

// Writes image to path as an 8-bit RGB PNG. The data go to a temporary file next to path
// that is renamed onto it when complete, so a failure never leaves a truncated PNG behind.
// Throws std::invalid_argument for an inconsistent or empty image and std::runtime_error
// if the file cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_PNG_WRITER_H_
