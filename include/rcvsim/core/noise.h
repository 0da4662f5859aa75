// Perlin gradient noise over the ground plane: colour variation of the terrain and the clumping
// of vegetation. Integer hashing only, so every platform gives the same values for a seed.
#pragma once

#include <cstdint>

namespace rcvsim {

/// 64 well-mixed bits for an integer lattice point: the corner values of every noise here.
uint64_t latticeHash(int64_t x, int64_t y, uint64_t seed);

/// Perlin's improved gradient noise at (x, y), in about [-1, 1]; 0 on every integer lattice point.
double perlinNoise(double x, double y, uint64_t seed);

/// Sum of `octaves` Perlin octaves, each twice the frequency and half the amplitude of the last,
/// starting at a wavelength of `feature_size`; normalised to about [-1, 1].
double fractalPerlin(double x, double y, double feature_size, int octaves, uint64_t seed);

}  // namespace rcvsim
