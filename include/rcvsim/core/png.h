// Reading PNG files that may be hostile (a heightmap, a golden image): the size, the file's
// length and stb's inflate buffers are bounded before and while decoding, and every failure
// names the file and says why. One decoder for the whole project (stb_image, PNG only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// What a PNG may be.
struct PngLimits {
  const char* what = "PNG";          ///< what errors call it ("PNG", "heightmap")
  int min_side = 1;                  ///< the smallest width and height (px)
  int max_side = 8192;               ///< the largest width and height (px)
  size_t max_file_bytes = 64 << 20;  ///< the largest file
};

/// A PNG's pixels in one of two layouts.
struct PngPixels {
  int width = 0;                 ///< pixels across
  int height = 0;                ///< pixels down, rows from the top
  std::vector<uint8_t> rgba8;    ///< 8-bit RGBA, when asked for
  std::vector<uint16_t> grey16;  ///< 16-bit grey (colour as its luminance), when asked for
};

/// The layout readPngPixels fills.
enum class PngLayout : uint8_t { Rgba8, Grey16 };

/// Reads `path` within `limits` as `layout`.
Result<PngPixels> readPngPixels(const std::string& path, const PngLimits& limits, PngLayout layout);

}  // namespace rcvsim
