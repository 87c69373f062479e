#include "sim/render/png_writer.h"

#include "src/common/staged_output.h"
#include "src/common/errors.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrms::render {

namespace {

// libpng reports errors through longjmp; keep the C part free of C++ objects whose
// destructors a longjmp would skip; the sink carries libpng's message out.
struct PngErrorSink {
  std::jmp_buf jump;
  char message[256];
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof(sink->message), "%s", message);
  std::longjmp(sink->jump, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

bool encode(std::FILE* file, const Image& image, png_bytep* rows, PngErrorSink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (png == nullptr) {
    std::snprintf(sink.message, sizeof(sink.message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(sink.jump) != 0) {
    png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
    if (sink.message[0] == '\0') {
      std::snprintf(sink.message, sizeof(sink.message), "png_create_info_struct failed");
    }
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path) {
  check_image_consistent(image);
  if (image.width == 0 || image.height == 0) {
    throw std::invalid_argument("write_png: expected a non-empty image, got " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  StagedFile staged(path);
  std::FILE* file = std::fopen(staged.partial().c_str(), "wb");
  if (file == nullptr) {
    throw OutputError("write_png: cannot open " + staged.partial().string() + ": " +
                             std::strerror(errno));
  }

  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t row_bytes = 3u * static_cast<std::size_t>(image.width);
  for (std::size_t row = 0; row < rows.size(); ++row) {
    // libpng's API is not const-correct; it only reads the rows
    rows[row] = const_cast<png_bytep>(image.rgb.data() + row * row_bytes);
  }
  PngErrorSink sink{};
  const bool encoded = encode(file, image, rows.data(), sink);
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !closed) {
    throw OutputError("write_png: writing " + path.string() + " failed: " +
                             (encoded ? std::string("close failed") : std::string(sink.message)));
  }
  staged.commit();
}

}  // namespace mrms::render
