#include "jpeg_codec.h"

#include <turbojpeg.h>

#include <algorithm>
#include <string>
#include <utility>

#include "link_picture.h"

namespace rcvsim::link {

size_t scanStart(const std::vector<uint8_t>& jpeg) {
  for (size_t at = 2; at + 4 <= jpeg.size();) {
    if (jpeg[at] != 0xFF) return 0;
    const uint8_t marker = jpeg[at + 1];
    at += 2 + (size_t(jpeg[at + 2]) << 8 | jpeg[at + 3]);
    if (marker == 0xDA) return std::min(at, jpeg.size());
  }
  return 0;
}

Result<JpegCodec> JpegCodec::create() {
  JpegCodec codec;
  codec.compressor_ = tjInitCompress();
  codec.decompressor_ = tjInitDecompress();
  if (!codec.compressor_ || !codec.decompressor_)
    return Error{"", 0, 0, "",
                 std::string("cannot set up the JPEG codec: ") + tjGetErrorStr2(nullptr)};
  return codec;
}

JpegCodec& JpegCodec::operator=(JpegCodec&& other) noexcept {
  if (this == &other) return *this;
  release();
  compressor_ = std::exchange(other.compressor_, nullptr);
  decompressor_ = std::exchange(other.decompressor_, nullptr);
  buffer_ = std::exchange(other.buffer_, nullptr);
  capacity_ = std::exchange(other.capacity_, 0);
  scaled_ = std::move(other.scaled_);
  decoded_ = std::move(other.decoded_);
  decoded_width_ = other.decoded_width_;
  decoded_height_ = other.decoded_height_;
  return *this;
}

JpegCodec::~JpegCodec() {
  release();
}

void JpegCodec::release() {
  if (compressor_) tjDestroy(compressor_);
  if (decompressor_) tjDestroy(decompressor_);
  tjFree(buffer_);
  compressor_ = decompressor_ = nullptr;
  buffer_ = nullptr;
  capacity_ = 0;
}

bool JpegCodec::encode(const Image& image, int divisor, int quality, std::vector<uint8_t>& out) {
  const int width = std::max(1, image.width / divisor);
  const int height = std::max(1, image.height / divisor);
  const unsigned char* pixels = image.rgba.data();
  if (divisor > 1) {
    boxDownscale(image, divisor, width, height, scaled_);
    pixels = scaled_.data();
  }
  const unsigned long capacity = tjBufSize(width, height, TJSAMP_420);
  if (capacity == static_cast<unsigned long>(-1)) return false;
  if (capacity > capacity_) {
    tjFree(buffer_);
    buffer_ = tjAlloc(int(capacity));
    capacity_ = buffer_ ? capacity : 0;
    if (!buffer_) return false;
  }
  unsigned long size = capacity_;
  if (tjCompress2(compressor_, pixels, width, width * 4, height, TJPF_RGBX, &buffer_, &size,
                  TJSAMP_420, quality, TJFLAG_FASTDCT | TJFLAG_NOREALLOC) != 0)
    return false;
  out.assign(buffer_, buffer_ + size);
  return true;
}

bool JpegCodec::decode(const std::vector<uint8_t>& jpeg) {
  int width = 0, height = 0, subsampling = 0, colorspace = 0;
  if (tjDecompressHeader3(decompressor_, jpeg.data(), jpeg.size(), &width, &height, &subsampling,
                          &colorspace) != 0 ||
      width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    return false;
  decoded_.resize(size_t(width) * height * 4);
  if (tjDecompress2(decompressor_, jpeg.data(), jpeg.size(), decoded_.data(), width, width * 4,
                    height, TJPF_RGBA, TJFLAG_FASTDCT) != 0)
    return false;
  decoded_width_ = width;
  decoded_height_ = height;
  return true;
}

}  // namespace rcvsim::link
