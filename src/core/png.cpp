#include "rcvsim/core/png.h"

#include <cstdlib>
#include <string_view>

#include "rcvsim/core/files.h"

namespace rcvsim::png_decoding {

// The largest block the current decode may take: twice the rows of 16-bit RGBA of its largest
// size (stb's inflate buffer doubles from its estimate). A deflate stream that inflates past it
// is refused, not followed.
thread_local size_t max_block_bytes = 0;

void* allocate(size_t bytes) {
  return bytes <= max_block_bytes ? std::malloc(bytes) : nullptr;
}

void* reallocate(void* block, size_t bytes) {
  return bytes <= max_block_bytes ? std::realloc(block, bytes) : nullptr;
}

}  // namespace rcvsim::png_decoding

// static linkage keeps stb_image private to this file, whatever else links stb; PNG only
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_MALLOC(bytes) rcvsim::png_decoding::allocate(bytes)
#define STBI_REALLOC(block, bytes) rcvsim::png_decoding::reallocate(block, bytes)
#define STBI_FREE(block) std::free(block)
#include <stb_image.h>

namespace rcvsim {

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

// why the size is refused, or empty
std::string sizeProblem(const PngLimits& limits, int width, int height) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height) + " pixels";
  if (width < limits.min_side || height < limits.min_side) {
    const std::string side = std::to_string(limits.min_side);
    return std::string(limits.what) + " is " + size + ", it must be at least " + side + " x " +
           side;
  }
  if (width > limits.max_side || height > limits.max_side) {
    const std::string side = std::to_string(limits.max_side);
    return std::string(limits.what) + " is " + size + ", more than the " + side + " x " + side +
           " allowed";
  }
  return "";
}

}  // namespace

Result<PngPixels> readPngPixels(const std::string& path, const PngLimits& limits,
                                PngLayout layout) {
  const std::string what = limits.what;
  Result<std::string> file = readFileLimited(path, limits.max_file_bytes, limits.what);
  if (!file) return file.errors();
  const auto* bytes = reinterpret_cast<const stbi_uc*>(file->data());
  const int length = int(file->size());
  // stb keeps the reason of an earlier failure, which must not be reported for this file
  stbi__g_failure_reason = nullptr;
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &w, &h, &channels))
    return decodeError(path, what == "PNG" ? "not a PNG" : "not a PNG " + what);
  if (const std::string problem = sizeProblem(limits, w, h); !problem.empty())
    return Error{path, 0, 0, "", problem};
  if (firstImageDataIsEmpty(file.value()))
    return Error{path, 0, 0, "", "the " + what + "'s first image data chunk (IDAT) is empty"};
  png_decoding::max_block_bytes = 2 * size_t(limits.max_side) * (size_t(limits.max_side) * 8 + 1);
  PngPixels out;
  if (layout == PngLayout::Rgba8) {
    stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, 4);
    if (!data) return decodeError(path, "cannot read " + what);
    out.rgba8.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
  } else {
    // every PNG colour type converts: grey as it is, colour to its luminance
    stbi_us* data = stbi_load_16_from_memory(bytes, length, &w, &h, &channels, 1);
    if (!data) return decodeError(path, "cannot read " + what);
    out.grey16.assign(data, data + size_t(w) * h);
    stbi_image_free(data);
  }
  out.width = w;
  out.height = h;
  return out;
}

}  // namespace rcvsim
