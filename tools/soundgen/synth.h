// Building blocks for the sound generator: a seeded PRNG, filters and additive events.
// Every sound is built in double precision and quantized once, so the output is deterministic.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace rcvsim::soundgen {

/// Sample rate of every generated sound (Hz).
inline constexpr int kSampleRate = 44100;

/// splitmix64: tiny, seedable and the same on every platform (std distributions are not).
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  /// Next raw 64-bit value.
  uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double range(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in [-1, 1): white noise.
  double bipolar() { return range(-1.0, 1.0); }

 private:
  uint64_t state_;
};

/// RBJ biquad; the generator needs low-, high- and band-pass shapes.
class Biquad {
 public:
  /// Low-pass at `cutoff` Hz.
  static Biquad lowPass(double cutoff, double q = 0.707);
  /// High-pass at `cutoff` Hz.
  static Biquad highPass(double cutoff, double q = 0.707);
  /// Band-pass around `center` Hz with unit gain at the centre.
  static Biquad bandPass(double center, double q);
  /// Filters one sample.
  double process(double x);

 private:
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  double x1_ = 0, x2_ = 0, y1_ = 0, y2_ = 0;
};

/// A mono sound under construction. A loop wraps every added event around its end, which
/// makes it seamless by construction.
class Sound {
 public:
  /// `seconds` long; `loop` makes additions wrap around.
  Sound(double seconds, bool loop);

  /// Length in frames.
  long frames() const { return static_cast<long>(samples_.size()); }
  /// Adds a damped sinusoid starting at `t0` s; a 1 ms attack keeps it click-free.
  void addTone(double t0, double freq, double decay, double amp);
  /// Adds a damped sinusoid whose frequency glides from `f_start` to `f_end` with time
  /// constant `glide` s: the pitch drop of a heavy thud or the rise of a rope taking load.
  void addGlide(double t0, double f_start, double f_end, double glide, double decay, double amp);
  /// Adds filtered white noise with an exponential envelope starting at `t0` s.
  void addNoise(double t0, double decay, double amp, Biquad filter, Rng& rng);
  /// Adds stationary filtered noise over the whole sound; for a loop it is filtered around
  /// the loop twice so the filter's state matches at the seam.
  void addBed(double amp, Biquad filter, Rng& rng);
  /// Applies `filter` to the whole sound (circularly for a loop).
  void filter(Biquad filter);
  /// Scales to the given peak, fades a one-shot's ends and quantizes to 16 bits.
  std::vector<int16_t> finish(double peak) const;

 private:
  void add(long index, double value);

  std::vector<double> samples_;
  bool loop_;
};

}  // namespace rcvsim::soundgen
