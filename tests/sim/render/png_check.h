#ifndef MRMS_TESTS_SIM_RENDER_PNG_CHECK_H_
#define MRMS_TESTS_SIM_RENDER_PNG_CHECK_H_

// Reading a PNG's signature and IHDR chunk by hand, as a check independent of libpng.

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace mrms::render::testing {

struct PngHeader {
  bool valid{false};
  std::string error;
  std::uint32_t width{0};
  std::uint32_t height{0};
};

// PNG (ISO/IEC 15948): 8-byte signature, then the IHDR chunk: length 13, type "IHDR",
// width and height as big-endian 32-bit integers.
inline PngHeader read_png_header(const std::filesystem::path& path) {
  PngHeader header;
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> bytes{};
  if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size())) {
    header.error = "shorter than a PNG header";
    return header;
  }
  constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (std::size_t i = 0; i < kSignature.size(); ++i) {
    if (bytes[i] != kSignature[i]) {
      header.error = "bad PNG signature";
      return header;
    }
  }
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
           (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
  };
  if (be32(8) != 13 || std::string(bytes.begin() + 12, bytes.begin() + 16) != "IHDR") {
    header.error = "first chunk is not a 13-byte IHDR";
    return header;
  }
  header.width = be32(16);
  header.height = be32(20);
  header.valid = true;
  return header;
}

}  // namespace mrms::render::testing

#endif  // MRMS_TESTS_SIM_RENDER_PNG_CHECK_H_
