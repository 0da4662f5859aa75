// The digital link's codec (internal, CPU only): camera pictures as 4:2:0 JPEG through
// TurboJPEG, with the buffers every frame reuses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rcvsim/core/result.h"
#include "rcvsim/render/image.h"

namespace rcvsim::link {

/// Where a JPEG's entropy-coded data starts: after its start-of-scan segment (0 when not found).
size_t scanStart(const std::vector<uint8_t>& jpeg);

/// One compressor and one decompressor.
class JpegCodec {
 public:
  /// Largest side decode() accepts (px).
  static constexpr int kMaxSide = 8192;
  /// Sets TurboJPEG up; fails with its reason.
  static Result<JpegCodec> create();
  JpegCodec(JpegCodec&& other) noexcept { *this = std::move(other); }
  JpegCodec& operator=(JpegCodec&& other) noexcept;
  JpegCodec(const JpegCodec&) = delete;
  JpegCodec& operator=(const JpegCodec&) = delete;
  ~JpegCodec();

  /// `image` at 1/divisor of its size, at `quality` (1..100), into `out`; false when TurboJPEG
  /// fails.
  bool encode(const Image& image, int divisor, int quality, std::vector<uint8_t>& out);
  /// Decodes `jpeg` into decoded(); false when it is not a JPEG of at most kMaxSide a side.
  bool decode(const std::vector<uint8_t>& jpeg);
  const std::vector<uint8_t>& decoded() const { return decoded_; }  ///< RGBA, top row first
  int decodedWidth() const { return decoded_width_; }               ///< of the last decode
  int decodedHeight() const { return decoded_height_; }             ///< of the last decode

 private:
  JpegCodec() = default;
  void release();
  void* compressor_ = nullptr;  // tjhandle
  void* decompressor_ = nullptr;
  unsigned char* buffer_ = nullptr;  // TurboJPEG's, sized for the largest frame so far
  unsigned long capacity_ = 0;
  std::vector<uint8_t> scaled_, decoded_;
  int decoded_width_ = 0, decoded_height_ = 0;
};

}  // namespace rcvsim::link
