// Damaged PNGs for the loader tests (heightmaps here, readPng in tests/render): a one-byte change
// in the deflate stream, or a header that claims another size than the data has.
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace rcvsim::test {

/// The bytes of a file.
inline std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// Writes `bytes` as the whole of a file.
inline void writeFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Sets the type of the image data's first deflate block to 3, which deflate reserves: one byte
/// changed, after which stb fails without giving a reason.
inline void breakFirstDeflateBlock(std::string& png) {
  // the IDAT chunk's data starts after its type; the 2-byte zlib header comes first, then the
  // block header: bit 0 is BFINAL, bits 1 and 2 the block type
  const size_t data = png.find("IDAT") + 4;
  png.at(data + 2) = char(png.at(data + 2) | 0x06);
}

/// Puts an empty IDAT chunk before the image data: a valid PNG on which stb copies from a null
/// buffer.
inline void insertEmptyImageData(std::string& png) {
  const size_t idat = png.find("IDAT") - 4;                           // at the chunk's length
  png.insert(idat, std::string("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12));  // the CRC of "IDAT"
}

/// Writes `width` x `height` into the header (IHDR), leaving the pixel data as it is.
inline void setPngSize(std::string& png, uint32_t width, uint32_t height) {
  constexpr size_t kWidthAt = 16, kHeightAt = 20;  // after the signature and IHDR's length, type
  for (size_t i = 0; i < 4; ++i) {
    png.at(kWidthAt + i) = char(width >> (24 - 8 * i));
    png.at(kHeightAt + i) = char(height >> (24 - 8 * i));
  }
}

}  // namespace rcvsim::test
