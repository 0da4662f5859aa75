// What a radio link does to a camera's picture (internal, CPU only): a stale feed greyed, a
// frame scaled down before it is sent and widened again when it arrives, and an analogue
// receiver's picture as its signal fades.
#pragma once

#include <cstdint>
#include <vector>

#include "rcvsim/core/random.h"
#include "rcvsim/render/image.h"

namespace rcvsim::link {

/// A feed that is not carried: its last frame desaturated and darkened to 60 %.
void greyOut(Image& image);
/// `image` at 1/divisor of its size (`width` x `height`) into `out`, each pixel its box's mean.
void boxDownscale(const Image& image, int divisor, int width, int height,
                  std::vector<uint8_t>& out);
/// One decoded row of `row_width` pixels widened to `width` by repeating pixels (blocky, as a
/// real receiver's scaler is).
void widenRow(const uint8_t* row, int row_width, uint8_t* out, int width);
/// The picture an analogue receiver shows at `quality` (0..1) at `time`: noise, snow, colour
/// lost and at last a torn, rolling picture; at 0 snow alone. Draws from `random`.
void degradeAnalogue(const Image& image, double time, double quality, SplitMix64& random,
                     Image& out);

}  // namespace rcvsim::link
