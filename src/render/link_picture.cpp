#include "link_picture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace rcvsim::link {

namespace {

// Rec. 601 luma in 0..255
int luma(const uint8_t* pixel) {
  return (77 * pixel[0] + 150 * pixel[1] + 29 * pixel[2]) >> 8;
}

// How an analogue picture fades as the signal weakens.
struct AnalogueFade {
  double noise;       // amplitude of the added noise (grey levels)
  double snow;        // share of pixels that are bright speckles
  double saturation;  // 1: full colour, 0: grey
  double tear;        // 0..1: rows torn sideways and the picture rolling
};

AnalogueFade analogueFade(double quality) {
  const double fade = 1.0 - quality;
  const double snow = quality < 0.6 ? (0.6 - quality) / 0.6 : 0.0;
  return {64.0 * fade * std::sqrt(fade), 0.6 * snow * snow, std::min(quality / 0.5, 1.0),
          quality < 0.3 ? (0.3 - quality) / 0.3 : 0.0};
}

// no picture at all: every pixel a random grey
void fillSnow(SplitMix64& random, Image& out) {
  for (size_t i = 0; i + 3 < out.rgba.size(); i += 4) {
    const uint8_t level = uint8_t(random.next() >> 56);
    out.rgba[i] = out.rgba[i + 1] = out.rgba[i + 2] = level;
    out.rgba[i + 3] = 255;
  }
}

// the fade in integers, for the per-pixel loop: saturation in 1/256, noise in grey levels, the
// snow threshold against 16 random bits
struct PixelFade {
  int saturation;
  int noise;
  uint32_t snow;
};

// one pixel through the faded signal; `bits` are its random draws
inline void fadePixel(const uint8_t* pixel, const PixelFade& fade, uint64_t bits, uint8_t* out) {
  out[3] = pixel[3];
  if ((bits & 0xFFFF) < fade.snow) {
    out[0] = out[1] = out[2] = uint8_t(192 + (bits >> 16 & 63));
    return;
  }
  const int grey = luma(pixel);
  // noise uniform in [-noise, noise]
  const int noise = int(((bits >> 32 & 0xFFFF) * uint64_t(2 * fade.noise + 1)) >> 16) - fade.noise;
  for (int c = 0; c < 3; ++c)
    out[c] =
        uint8_t(std::clamp(grey + (((pixel[c] - grey) * fade.saturation) >> 8) + noise, 0, 255));
}

}  // namespace

// a feed that is not carried: its last frame desaturated and darkened to 60 %
void greyOut(Image& image) {
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    const uint8_t grey = uint8_t(luma(&image.rgba[i]) * 154 >> 8);
    image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = grey;
  }
}

// the image at 1/divisor of its size, each pixel the mean of its box
void boxDownscale(const Image& image, int divisor, int width, int height,
                  std::vector<uint8_t>& out) {
  out.resize(size_t(width) * height * 4);
  for (int y = 0; y < height; ++y) {
    const int y0 = y * divisor, y1 = std::min(y0 + divisor, image.height);
    for (int x = 0; x < width; ++x) {
      const int x0 = x * divisor, x1 = std::min(x0 + divisor, image.width);
      int sum[3] = {0, 0, 0};
      for (int sy = y0; sy < y1; ++sy) {
        for (int sx = x0; sx < x1; ++sx) {
          const uint8_t* pixel = image.at(sx, sy);
          for (int c = 0; c < 3; ++c) sum[c] += pixel[c];
        }
      }
      const int count = (y1 - y0) * (x1 - x0);
      uint8_t* target = out.data() + (size_t(y) * width + x) * 4;
      for (int c = 0; c < 3; ++c) target[c] = uint8_t((sum[c] + count / 2) / count);
      target[3] = 255;
    }
  }
}

// one decoded row widened to the camera's width by repeating pixels (blocky, as a real
// receiver's scaler is)
void widenRow(const uint8_t* row, int row_width, uint8_t* out, int width) {
  if (row_width == width) {
    std::memcpy(out, row, size_t(width) * 4);
    return;
  }
  for (int x = 0; x < width; ++x) {
    std::memcpy(out + size_t(x) * 4, row + size_t(int64_t(x) * row_width / width) * 4, 4);
  }
}

// The picture an analogue receiver shows at `quality` (0..1): noise, snow, colour lost and at
// last a torn, rolling picture; at 0 snow alone.
void degradeAnalogue(const Image& image, double time, double quality, SplitMix64& random,
                     Image& out) {
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(image.rgba.size());
  if (quality >= 1.0) {
    std::copy(image.rgba.begin(), image.rgba.end(), out.rgba.begin());
    return;
  }
  if (!(quality > 0.0)) {
    fillSnow(random, out);
    return;
  }
  const AnalogueFade fade = analogueFade(quality);
  // the picture rolls by up to half its height a second, rows tear by up to a tenth of its width
  const double turns = time * fade.tear * 0.5;
  const int roll = int((turns - std::floor(turns)) * image.height) % image.height;
  const double phase = random.uniform(0.0, 2.0 * std::numbers::pi);
  const PixelFade pixel_fade{int(std::lround(256 * fade.saturation)), int(std::lround(fade.noise)),
                             uint32_t(std::lround(65536 * fade.snow))};
  for (int y = 0; y < image.height; ++y) {
    const int source_y = (y + roll) % image.height;
    const double wave = std::sin(0.07 * y + 9.0 * time + phase);
    const int shift = int(std::lround(fade.tear * 0.1 * image.width * wave));
    // a torn row wraps around: the source column runs on from `start` without a modulo
    int source_x = ((shift % image.width) + image.width) % image.width;
    const uint8_t* row = image.at(0, source_y);
    uint8_t* to = out.at(0, y);
    for (int x = 0; x < image.width; ++x, to += 4) {
      fadePixel(row + size_t(source_x) * 4, pixel_fade, random.next(), to);
      if (++source_x == image.width) source_x = 0;
    }
  }
}

}  // namespace rcvsim::link
