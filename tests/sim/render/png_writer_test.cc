#include "sim/render/png_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "sim/render/subprocess.h"
#include "tests/sim/render/png_check.h"
#include "tests/sim/render/test_support.h"

namespace mrms::render {
namespace {

using testing::ScratchDirectory;

TEST(PngWriterTest, WritesAValidPngThatDecodesToTheSamePixels) {
  const ScratchDirectory dir("png");
  const Image image = testing::make_test_pattern(64, 48, 3);
  const std::filesystem::path path = dir.path() / "pattern.png";
  write_png(image, path);

  const testing::PngHeader header = testing::read_png_header(path);
  ASSERT_TRUE(header.valid) << header.error;
  EXPECT_EQ(header.width, 64u);
  EXPECT_EQ(header.height, 48u);

  // independent decoder: ffmpeg back to raw RGB must give the bytes we wrote (PNG is lossless)
  const std::filesystem::path raw = dir.path() / "pattern.rgb";
  const ProcessExit decode = run_process({"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-i",
                                          path.string(), "-f", "rawvideo", "-pix_fmt", "rgb24",
                                          raw.string()});
  ASSERT_TRUE(decode.succeeded()) << decode.describe() << ": " << decode.stderr_text;
  std::ifstream in(raw, std::ios::binary);
  const std::vector<std::uint8_t> decoded{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(decoded, image.rgb);
}

TEST(PngWriterTest, RejectsInconsistentImagesWithoutWriting) {
  const ScratchDirectory dir("png-bad");
  Image image{4, 4, std::vector<std::uint8_t>(10)};
  EXPECT_THROW(write_png(image, dir.path() / "bad.png"), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(PngWriterTest, UnwritableDirectoryIsAnError) {
  EXPECT_THROW(write_png(testing::make_test_pattern(4, 4, 0), "/nonexistent-dir-mrms/x.png"),
               std::runtime_error);
}

}  // namespace
}  // namespace mrms::render
