// rcvsim-soundgen OUT_DIR: synthesizes the simulator's sounds (assets/sounds/*.wav).
// Deterministic: the same build writes the same bytes, and a test compares them with the
// committed files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rcvsim/audio/wav.h"
#include "synth.h"

namespace {

using rcvsim::soundgen::Biquad;
using rcvsim::soundgen::Rng;
using rcvsim::soundgen::Sound;

// 4-cylinder four-stroke diesel at the 800 rpm idle the engine model assumes: two firings
// per crank revolution. 0.9 s holds exactly 24 firings (6 engine cycles), so the loop's
// every component repeats at the seam.
constexpr double kIdleRpm = 800.0;
constexpr double kFiringHz = kIdleRpm / 60.0 * 2.0;
constexpr int kEngineFirings = 24;

std::vector<int16_t> engineLoop() {
  Rng rng(0xE9619E01);
  Sound s(kEngineFirings / kFiringHz, true);
  // cylinders never fire quite alike; the pattern repeats every engine cycle and gives the
  // half-order "lope" of a real diesel
  const double cylinder_gain[4] = {1.0, 0.86, 0.95, 0.9};
  for (int n = 0; n < kEngineFirings; ++n) {
    const double t = n / kFiringHz;
    const double g = cylinder_gain[n % 4] * rng.range(0.95, 1.05);
    s.addTone(t, 58.0, 0.020, 1.0 * g);                                 // exhaust pulse
    s.addTone(t, 137.0, 0.011, 0.45 * g);                               // block resonance
    s.addNoise(t, 0.006, 1.4 * g, Biquad::bandPass(1100.0, 1.2), rng);  // combustion clatter
    s.addNoise(t, 0.015, 0.9 * g, Biquad::lowPass(400.0), rng);         // exhaust breath
  }
  s.addBed(0.25, Biquad::lowPass(250.0), rng);         // intake and fan roar
  s.addBed(0.05, Biquad::bandPass(2400.0, 2.0), rng);  // injector tick, fan hiss
  s.filter(Biquad::highPass(25.0));                    // no DC or sub-audio
  return s.finish(0.8);
}

// one second holds ten track links passing the sprocket at the reference speed
std::vector<int16_t> trackRumbleLoop() {
  Rng rng(0x7BAC4);
  Sound s(1.0, true);
  constexpr int kLinks = 10;
  for (int k = 0; k < kLinks; ++k) {
    const double t = (k + rng.range(-0.04, 0.04)) / kLinks;
    const double g = rng.range(0.7, 1.0);
    s.addTone(t, rng.range(80.0, 92.0), 0.030, 0.9 * g);  // lug hitting the ground
    // rubber tracks: the steel inserts ring only faintly against the sprocket
    s.addTone(t, rng.range(400.0, 440.0), 0.020, 0.18 * g);
    s.addTone(t, rng.range(700.0, 760.0), 0.015, 0.12 * g);
    s.addNoise(t, 0.005, 0.5 * g, Biquad::bandPass(1800.0, 1.0), rng);  // grit
  }
  s.addBed(0.9, Biquad::lowPass(110.0), rng);         // ground rumble
  s.addBed(0.12, Biquad::bandPass(500.0, 0.8), rng);  // rollers and gravel
  s.filter(Biquad::highPass(25.0));
  return s.finish(0.8);
}

std::vector<int16_t> impact() {
  Rng rng(0x1A9AC7);
  Sound s(0.8, false);
  s.addGlide(0.0, 140.0, 45.0, 0.05, 0.12, 1.0);
  s.addNoise(0.0, 0.04, 1.2, Biquad::lowPass(1200.0), rng);
  s.addTone(0.0, 310.0, 0.15, 0.12);  // hull ringing
  return s.finish(0.9);
}

std::vector<int16_t> breakGlass() {
  Rng rng(0x61A55);
  Sound s(1.4, false);
  s.addNoise(0.0, 0.015, 1.0, Biquad::highPass(3000.0), rng);  // the crack
  s.addNoise(0.0, 0.08, 0.4, Biquad::highPass(5000.0), rng);   // shatter
  for (int i = 0; i < 70; ++i) {
    const double u = rng.uniform();
    const double t = 0.005 + 0.9 * u * u;  // shards land densely at first, then trickle
    const double f = rng.range(2500.0, 9000.0);
    const double a = rng.range(0.15, 0.5) * (1.0 - t);
    const double d = rng.range(0.02, 0.12);
    s.addTone(t, f, d, a);
    s.addTone(t, f * 2.31, d * 0.6, a * 0.5);
  }
  return s.finish(0.8);
}

std::vector<int16_t> breakWood() {
  Rng rng(0x3009D);
  Sound s(0.9, false);
  s.addNoise(0.0, 0.010, 1.2, Biquad::bandPass(1800.0, 1.0), rng);  // crack
  s.addTone(0.0, 190.0, 0.05, 0.7);                                 // knock of the plank
  s.addTone(0.01, 420.0, 0.08, 0.2);                                // creak
  for (int i = 0; i < 25; ++i) {                                    // splinters
    const double t = rng.range(0.01, 0.35);
    s.addNoise(t, rng.range(0.003, 0.008), rng.range(0.3, 0.8),
               Biquad::bandPass(rng.range(800.0, 3000.0), 1.5), rng);
  }
  return s.finish(0.85);
}

std::vector<int16_t> breakBrick() {
  Rng rng(0xB41C);
  Sound s(1.1, false);
  s.addTone(0.0, 110.0, 0.06, 0.8);
  s.addNoise(0.0, 0.25, 0.6, Biquad::bandPass(600.0, 0.8), rng);  // crumbling
  for (int i = 0; i < 30; ++i) {                                  // falling pieces
    const double t = rng.range(0.03, 0.8);
    const double a = rng.range(0.15, 0.5);
    s.addTone(t, rng.range(250.0, 900.0), 0.015, a);
    s.addNoise(t, 0.004, a, Biquad::bandPass(1500.0, 1.0), rng);
  }
  return s.finish(0.85);
}

std::vector<int16_t> breakConcrete() {
  Rng rng(0xC0C4E7E);
  Sound s(1.5, false);
  s.addGlide(0.0, 105.0, 35.0, 0.06, 0.2, 1.0);                    // heavy thump
  s.addNoise(0.0, 0.02, 0.9, Biquad::bandPass(1200.0, 1.0), rng);  // crack
  s.addNoise(0.0, 0.45, 0.35, Biquad::lowPass(2500.0), rng);       // grit and dust
  for (int i = 0; i < 40; ++i) {                                   // chunks
    const double t = rng.range(0.05, 1.1);
    const double a = rng.range(0.1, 0.45) * (1.2 - t);
    s.addTone(t, rng.range(150.0, 600.0), 0.02, a);
    s.addNoise(t, 0.005, a, Biquad::bandPass(1000.0, 1.0), rng);
  }
  return s.finish(0.9);
}

std::vector<int16_t> ropeTaut() {
  Rng rng(0x90BE);
  Sound s(0.8, false);
  s.addNoise(0.0, 0.005, 0.5, Biquad::highPass(2000.0), rng);  // snap
  for (int k = 1; k <= 6; ++k)  // the rope twangs and rises in pitch as it takes the load
    s.addGlide(0.0, 80.0 * k, 105.0 * k, 0.1, 0.25 / std::sqrt(k), 1.0 / k);
  s.addNoise(0.0, 0.15, 0.5, Biquad::bandPass(700.0, 4.0), rng);  // creak of the fibres
  return s.finish(0.7);
}

std::vector<int16_t> attach() {
  Rng rng(0xA77AC);
  Sound s(0.35, false);
  for (double t : {0.0, 0.06}) {  // hook meets the eye, then the latch snaps shut
    s.addTone(t, 1800.0, 0.03, 0.5);
    s.addTone(t, 2650.0, 0.025, 0.35);
    s.addTone(t, 4100.0, 0.02, 0.25);
    s.addTone(t, 220.0, 0.03, 0.6);
    s.addNoise(t, 0.003, 0.4, Biquad::highPass(3000.0), rng);
  }
  return s.finish(0.6);
}

std::vector<int16_t> release() {
  Rng rng(0x4E1EA5E);
  Sound s(0.5, false);
  s.addTone(0.0, 160.0, 0.05, 0.8);
  s.addTone(0.0, 1400.0, 0.05, 0.3);
  s.addTone(0.0, 2300.0, 0.04, 0.2);
  for (int i = 0; i < 6; ++i) {  // the free hook rattles
    const double t = 0.08 + 0.04 * i + rng.range(0.0, 0.015);
    s.addTone(t, rng.range(2000.0, 3500.0), 0.01, 0.3 * (1.0 - i / 7.0));
  }
  return s.finish(0.6);
}

std::vector<int16_t> gearShift() {
  Rng rng(0x6EA4);
  Sound s(0.4, false);
  s.addTone(0.0, 130.0, 0.05, 1.0);                            // dog clutch engages
  s.addTone(0.07, 95.0, 0.06, 0.7);                            // drivetrain takes up slack
  s.addTone(0.0, 2600.0, 0.008, 0.3);                          // selector fork
  s.addNoise(0.0, 0.004, 0.3, Biquad::highPass(2500.0), rng);  // click
  return s.finish(0.6);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: rcvsim-soundgen OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out_dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const std::pair<const char*, std::function<std::vector<int16_t>()>> sounds[] = {
      {"engine_loop.wav", engineLoop},
      {"track_rumble_loop.wav", trackRumbleLoop},
      {"impact.wav", impact},
      {"break_glass.wav", breakGlass},
      {"break_wood.wav", breakWood},
      {"break_brick.wav", breakBrick},
      {"break_concrete.wav", breakConcrete},
      {"rope_taut.wav", ropeTaut},
      {"attach.wav", attach},
      {"release.wav", release},
      {"gear_shift.wav", gearShift},
  };
  for (const auto& [name, make] : sounds) {
    const rcvsim::Status st =
        rcvsim::writeWav((out_dir / name).string(), make(), rcvsim::soundgen::kSampleRate);
    if (!st) {
      std::fprintf(stderr, "%s", st.describeErrors().c_str());
      return 1;
    }
  }
  return 0;
}
