#ifndef MRMS_SIM_RENDER_IMAGE_H_
#define MRMS_SIM_RENDER_IMAGE_H_

// An 8-bit RGB raster in memory, the common currency of the render layer.

#include <cstdint>
#include <vector>

namespace mrms::render {

// 8-bit RGB image, rows stored top-row-first, pixels left to right, 3 bytes per pixel.
// rgb.size() == 3 * width * height.
struct Image {
  int width{0};               // [px]
  int height{0};              // [px]
  std::vector<std::uint8_t> rgb;
};

// Throws std::invalid_argument unless width and height are positive and even, naming the
// offending value. H.264 with yuv420p chroma subsampling needs even frame sizes, and every
// frame we render may end up in a clip, so the renderer and the encoder share this rule.
void check_even_frame_size(int width_px, int height_px);

// Throws std::invalid_argument unless image.rgb holds exactly 3 * width * height bytes.
void check_image_consistent(const Image& image);

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_IMAGE_H_
