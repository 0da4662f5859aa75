#include "rcvsim/render/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>

#include "rcvsim/core/files.h"

namespace rcvsim::png_decoding {

// The largest block decoding a PNG may take: twice the rows of 16-bit RGBA of the largest size
// (stb's inflate buffer doubles from its estimate). A deflate stream that inflates past it is
// refused, not followed.
constexpr size_t kMaxBlockBytes = 2 * size_t(kMaxPngSide) * (size_t(kMaxPngSide) * 8 + 1);

void* allocate(size_t bytes) {
  return bytes <= kMaxBlockBytes ? std::malloc(bytes) : nullptr;
}

void* reallocate(void* block, size_t bytes) {
  return bytes <= kMaxBlockBytes ? std::realloc(block, bytes) : nullptr;
}

}  // namespace rcvsim::png_decoding

// Static so another target's own stb implementation cannot clash with these at link time.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_MALLOC(bytes) rcvsim::png_decoding::allocate(bytes)
#define STBI_REALLOC(block, bytes) rcvsim::png_decoding::reallocate(block, bytes)
#define STBI_FREE(block) std::free(block)
#include <stb_image.h>

namespace rcvsim {

Image Image::crop(int x, int y, int w, int h) const {
  Image out;
  const int x0 = std::clamp(x, 0, width), y0 = std::clamp(y, 0, height);
  out.width = std::clamp(x + w, 0, width) - x0;
  out.height = std::clamp(y + h, 0, height) - y0;
  out.rgba.resize(size_t(out.width) * out.height * 4);
  for (int row = 0; row < out.height; ++row)
    std::copy_n(at(x0, y0 + row), size_t(out.width) * 4, out.at(0, row));
  return out;
}

Status writePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    return Error{path, 0, 0, "", "cannot write an empty image"};
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                      image.width * 4))
    return Error{path, 0, 0, "", "cannot write PNG (does the folder exist?)"};
  return Ok{};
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

Result<Image> readPng(const std::string& path) {
  Result<std::string> file = readFileLimited(path, kMaxPngFileBytes, "PNG");
  if (!file) return file.errors();
  const auto* bytes = reinterpret_cast<const stbi_uc*>(file->data());
  const int length = int(file->size());
  // stb keeps the reason of an earlier failure, which must not be reported for this file
  stbi__g_failure_reason = nullptr;
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &w, &h, &channels))
    return decodeError(path, "not a PNG");
  if (w > kMaxPngSide || h > kMaxPngSide) {
    const std::string side = std::to_string(kMaxPngSide);
    return Error{path, 0, 0, "",
                 "PNG is " + std::to_string(w) + " x " + std::to_string(h) +
                     " pixels, more than the " + side + " x " + side + " allowed"};
  }
  if (firstImageDataIsEmpty(file.value()))
    return Error{path, 0, 0, "", "the PNG's first image data chunk (IDAT) is empty"};
  stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, 4);
  if (!data) return decodeError(path, "cannot read PNG");
  Image image{w, h, std::vector<uint8_t>(data, data + size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

double psnr(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.empty()) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(a.rgba[i]) - double(b.rgba[i]);
    sum += d * d;
  }
  const double mse = sum / (double(a.rgba.size()) * 0.75);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace rcvsim
