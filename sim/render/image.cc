#include "sim/render/image.h"

#include <stdexcept>
#include <string>

namespace mrms::render {

namespace {

void check_even_positive(const char* name, int value_px) {
  if (value_px <= 0 || value_px % 2 != 0) {
    throw std::invalid_argument(std::string("frame ") + name +
                                ": expected a positive even number of pixels (H.264 yuv420p), got " +
                                std::to_string(value_px));
  }
}

}  // namespace

void check_even_frame_size(int width_px, int height_px) {
  check_even_positive("width", width_px);
  check_even_positive("height", height_px);
}

void check_image_consistent(const Image& image) {
  if (image.width < 0 || image.height < 0) {
    throw std::invalid_argument("image size: expected non-negative width and height, got " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  const std::size_t expected = 3u * static_cast<std::size_t>(image.width) *
                               static_cast<std::size_t>(image.height);
  if (image.rgb.size() != expected) {
    throw std::invalid_argument("image rgb buffer: expected " + std::to_string(expected) +
                                " bytes for " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", got " +
                                std::to_string(image.rgb.size()));
  }
}

}  // namespace mrms::render
