#include "rcvsim/world/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "rcvsim/core/files.h"
#include "rcvsim/core/noise.h"

namespace rcvsim::heightmap_decoding {

// The largest block decoding a heightmap may take: twice the rows of 16-bit RGBA of the largest
// size (stb's inflate buffer doubles from its estimate). A deflate stream that inflates past it
// is refused, not followed.
constexpr size_t kMaxBlockBytes =
    2 * size_t(kMaxHeightmapSide) * (size_t(kMaxHeightmapSide) * 8 + 1);

void* allocate(size_t bytes) {
  return bytes <= kMaxBlockBytes ? std::malloc(bytes) : nullptr;
}

void* reallocate(void* block, size_t bytes) {
  return bytes <= kMaxBlockBytes ? std::realloc(block, bytes) : nullptr;
}

}  // namespace rcvsim::heightmap_decoding

// static linkage keeps stb_image private to this file, whatever else links stb; PNG only
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_MALLOC(bytes) rcvsim::heightmap_decoding::allocate(bytes)
#define STBI_REALLOC(block, bytes) rcvsim::heightmap_decoding::reallocate(block, bytes)
#define STBI_FREE(block) std::free(block)
#include <stb_image.h>

namespace rcvsim {

namespace {

// integer hash to [0, 1): deterministic on every platform, unlike std::hash or rand()
double latticeValue(int64_t x, int64_t y, uint64_t seed) {
  return static_cast<double>(latticeHash(x, y, seed) >> 11) * 0x1.0p-53;
}

double smoothstep(double t) {
  return t * t * (3.0 - 2.0 * t);
}

double valueNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double tx = smoothstep(x - fx), ty = smoothstep(y - fy);
  const double a = latticeValue(ix, iy, seed), b = latticeValue(ix + 1, iy, seed);
  const double c = latticeValue(ix, iy + 1, seed), d = latticeValue(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

Heightfield makeGrid(int columns, int rows, double spacing) {
  Heightfield field;
  field.columns = columns;
  field.rows = rows;
  field.spacing = spacing;
  field.heights.assign(size_t(columns) * rows, 0.0);
  return field;
}

}  // namespace

Heightfield makeProceduralTerrain(const ProceduralTerrainDef& def) {
  Heightfield field = makeGrid(def.columns, def.rows, def.spacing);
  for (int r = 0; r < def.rows; ++r) {
    for (int c = 0; c < def.columns; ++c) {
      const double x = field.minX() + c * def.spacing, y = field.minY() + r * def.spacing;
      double sum = 0, amplitude = 1, norm = 0, frequency = 1.0 / def.feature_size;
      for (int o = 0; o < def.octaves; ++o) {
        sum += amplitude * valueNoise(x * frequency, y * frequency, def.seed + o);
        norm += amplitude;
        amplitude *= 0.5;
        frequency *= 2.0;
      }
      // the yard in the middle is level; hills rise smoothly over 15 m beyond it
      const double distance = std::hypot(x, y);
      const double rise = smoothstep(std::clamp((distance - def.flat_radius) / 15.0, 0.0, 1.0));
      field.heights[size_t(r) * def.columns + c] = def.amplitude * rise * (sum / norm);
    }
  }
  return field;
}

Heightfield makeFlatTerrain(int columns, int rows, double spacing) {
  return makeGrid(columns, rows, spacing);
}

Heightfield makeSlopeTerrain(int columns, int rows, double spacing, double slope_deg) {
  Heightfield field = makeGrid(columns, rows, spacing);
  const double gradient = std::tan(slope_deg * M_PI / 180.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      field.heights[size_t(r) * columns + c] = (field.minX() + c * spacing) * gradient;
  return field;
}

namespace {

// stb copies an empty first IDAT chunk out of a null buffer (undefined behaviour), so such a file,
// valid but odd, is refused before stb reads it
bool firstImageDataIsEmpty(std::string_view png) {
  // a chunk is its length and type (the header), its data and a CRC
  constexpr size_t kSignature = 8, kChunkHeader = 8, kCrc = 4;
  for (size_t at = kSignature; png.size() - at >= kChunkHeader;) {
    uint32_t length = 0;
    for (size_t i = 0; i < 4; ++i) length = length << 8 | uint8_t(png[at + i]);
    if (png.substr(at + 4, 4) == "IDAT") return length == 0;
    if (png.size() - at - kChunkHeader < size_t(length) + kCrc) return false;  // stb says so
    at += kChunkHeader + length + kCrc;
  }
  return false;
}

// stb's reason for the last failure, where it gave one (for some corrupt data it gives none)
Error decodeError(const std::string& path, const std::string& what) {
  const char* reason = stbi_failure_reason();
  return Error{path, 0, 0, "",
               what + ": " + (reason ? reason : "the file is truncated or corrupt")};
}

}  // namespace

Result<Heightfield> loadHeightmapImage(const std::string& path, double spacing, double min_height,
                                       double max_height) {
  Result<std::string> file = readFileLimited(path, kMaxHeightmapFileBytes, "heightmap");
  if (!file) return file.errors();
  const auto* bytes = reinterpret_cast<const stbi_uc*>(file->data());
  const int length = int(file->size());
  // stb keeps the reason of an earlier failure, which must not be reported for this file
  stbi__g_failure_reason = nullptr;
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &width, &height, &channels))
    return decodeError(path, "not a PNG heightmap");
  const std::string size = std::to_string(width) + " x " + std::to_string(height) + " pixels";
  if (width < 2 || height < 2)
    return Error{path, 0, 0, "", "heightmap is " + size + ", it must be at least 2 x 2"};
  if (width > kMaxHeightmapSide || height > kMaxHeightmapSide) {
    const std::string side = std::to_string(kMaxHeightmapSide);
    return Error{path, 0, 0, "",
                 "heightmap is " + size + ", more than the " + side + " x " + side + " allowed"};
  }
  if (firstImageDataIsEmpty(file.value()))
    return Error{path, 0, 0, "", "the heightmap's first image data chunk (IDAT) is empty"};
  // every PNG colour type converts: grey as it is, colour to its luminance
  stbi_us* pixels = stbi_load_16_from_memory(bytes, length, &width, &height, &channels, 1);
  if (!pixels) return decodeError(path, "cannot read heightmap");
  Heightfield field = makeGrid(width, height, spacing);
  // image rows run top to bottom (north to south); the grid's rows run south to north
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c)
      field.heights[size_t(r) * width + c] =
          min_height +
          (max_height - min_height) * pixels[size_t(height - 1 - r) * width + c] / 65535.0;
  stbi_image_free(pixels);
  return field;
}

}  // namespace rcvsim
