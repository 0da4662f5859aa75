#include "synth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rcvsim::soundgen {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// long enough for an exponential envelope to fall below 16-bit resolution
constexpr double kDecaysToSilence = 12.0;
constexpr double kAttack = 0.001;

double attack(double t) {
  return 1.0 - std::exp(-t / kAttack);
}

}  // namespace

uint64_t Rng::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

Biquad Biquad::lowPass(double cutoff, double q) {
  const double w = kTwoPi * cutoff / kSampleRate;
  const double alpha = std::sin(w) / (2.0 * q);
  const double a0 = 1.0 + alpha;
  Biquad f;
  f.b0_ = (1.0 - std::cos(w)) / 2.0 / a0;
  f.b1_ = (1.0 - std::cos(w)) / a0;
  f.b2_ = f.b0_;
  f.a1_ = -2.0 * std::cos(w) / a0;
  f.a2_ = (1.0 - alpha) / a0;
  return f;
}

Biquad Biquad::highPass(double cutoff, double q) {
  const double w = kTwoPi * cutoff / kSampleRate;
  const double alpha = std::sin(w) / (2.0 * q);
  const double a0 = 1.0 + alpha;
  Biquad f;
  f.b0_ = (1.0 + std::cos(w)) / 2.0 / a0;
  f.b1_ = -(1.0 + std::cos(w)) / a0;
  f.b2_ = f.b0_;
  f.a1_ = -2.0 * std::cos(w) / a0;
  f.a2_ = (1.0 - alpha) / a0;
  return f;
}

Biquad Biquad::bandPass(double center, double q) {
  const double w = kTwoPi * center / kSampleRate;
  const double alpha = std::sin(w) / (2.0 * q);
  const double a0 = 1.0 + alpha;
  Biquad f;
  f.b0_ = alpha / a0;
  f.b1_ = 0.0;
  f.b2_ = -alpha / a0;
  f.a1_ = -2.0 * std::cos(w) / a0;
  f.a2_ = (1.0 - alpha) / a0;
  return f;
}

double Biquad::process(double x) {
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

Sound::Sound(double seconds, bool loop)
    : samples_(static_cast<size_t>(std::lround(seconds * kSampleRate)), 0.0), loop_(loop) {}

void Sound::add(long index, double value) {
  const long n = frames();
  if (loop_) {
    samples_[static_cast<size_t>(((index % n) + n) % n)] += value;
  } else if (index >= 0 && index < n) {
    samples_[static_cast<size_t>(index)] += value;
  }
}

void Sound::addTone(double t0, double freq, double decay, double amp) {
  addGlide(t0, freq, freq, 1.0, decay, amp);
}

void Sound::addGlide(double t0, double f_start, double f_end, double glide, double decay,
                     double amp) {
  const long start = std::lround(t0 * kSampleRate);
  const long length = std::min(std::lround(kDecaysToSilence * decay * kSampleRate), frames());
  double phase = 0.0;
  for (long i = 0; i < length; ++i) {
    const double t = static_cast<double>(i) / kSampleRate;
    const double freq = f_end + (f_start - f_end) * std::exp(-t / glide);
    add(start + i, amp * attack(t) * std::exp(-t / decay) * std::sin(phase));
    phase += kTwoPi * freq / kSampleRate;
  }
}

void Sound::addNoise(double t0, double decay, double amp, Biquad filter, Rng& rng) {
  const long start = std::lround(t0 * kSampleRate);
  const long length = std::min(std::lround(kDecaysToSilence * decay * kSampleRate), frames());
  for (long i = 0; i < length; ++i) {
    const double t = static_cast<double>(i) / kSampleRate;
    add(start + i, amp * attack(t) * std::exp(-t / decay) * filter.process(rng.bipolar()));
  }
}

void Sound::addBed(double amp, Biquad filter, Rng& rng) {
  std::vector<double> noise(samples_.size());
  for (double& x : noise) x = rng.bipolar();
  if (loop_)
    for (double x : noise) filter.process(x);  // warm-up lap: the seam sees the steady state
  for (size_t i = 0; i < noise.size(); ++i) samples_[i] += amp * filter.process(noise[i]);
}

void Sound::filter(Biquad filter) {
  if (loop_)
    for (double x : samples_) filter.process(x);
  for (double& x : samples_) x = filter.process(x);
}

std::vector<int16_t> Sound::finish(double peak) const {
  double max_abs = 0.0;
  for (double x : samples_) max_abs = std::max(max_abs, std::abs(x));
  const double scale = max_abs > 0.0 ? peak * 32767.0 / max_abs : 0.0;
  const long n = frames();
  const long fade = loop_ ? 0 : std::min(n / 4, std::lround(0.02 * kSampleRate));
  std::vector<int16_t> out(samples_.size());
  for (long i = 0; i < n; ++i) {
    double gain = scale;
    if (i >= n - fade) gain *= static_cast<double>(n - 1 - i) / static_cast<double>(fade);
    const double v = std::clamp(samples_[static_cast<size_t>(i)] * gain, -32768.0, 32767.0);
    out[static_cast<size_t>(i)] = static_cast<int16_t>(std::lround(v));
  }
  return out;
}

}  // namespace rcvsim::soundgen
