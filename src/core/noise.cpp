#include "rcvsim/core/noise.h"

#include <cmath>

namespace rcvsim {

uint64_t latticeHash(int64_t x, int64_t y, uint64_t seed) {
  uint64_t h = seed * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(x) * 0xBF58476D1CE4E5B9ull ^
               static_cast<uint64_t>(y) * 0x94D049BB133111EBull;
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return h;
}

namespace {

// one of eight unit gradients (the axes and diagonals) dotted with the offset from its corner
double gradient(uint64_t hash, double dx, double dy) {
  constexpr double d = 0.70710678118654752;
  static constexpr double kGradients[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                              {d, d}, {-d, d}, {d, -d}, {-d, -d}};
  const double* g = kGradients[hash & 7];
  return g[0] * dx + g[1] * dy;
}

// 6t^5 - 15t^4 + 10t^3: continuous second derivative, so no creases along the lattice
double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

}  // namespace

double perlinNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double dx = x - fx, dy = y - fy;
  const double n00 = gradient(latticeHash(ix, iy, seed), dx, dy);
  const double n10 = gradient(latticeHash(ix + 1, iy, seed), dx - 1, dy);
  const double n01 = gradient(latticeHash(ix, iy + 1, seed), dx, dy - 1);
  const double n11 = gradient(latticeHash(ix + 1, iy + 1, seed), dx - 1, dy - 1);
  const double u = fade(dx), v = fade(dy);
  const double bottom = n00 + u * (n10 - n00), top = n01 + u * (n11 - n01);
  // the largest value of 2-D gradient noise is sqrt(1/2): scale it to about 1
  return 1.41421356237 * (bottom + v * (top - bottom));
}

double fractalPerlin(double x, double y, double feature_size, int octaves, uint64_t seed) {
  double sum = 0.0, amplitude = 1.0, total = 0.0, frequency = 1.0 / feature_size;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * perlinNoise(x * frequency, y * frequency, seed + uint64_t(o));
    total += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return total > 0 ? sum / total : 0.0;
}

}  // namespace rcvsim
