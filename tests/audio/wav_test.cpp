// WAV files: the committed sounds are what rcvsim-soundgen writes, loops are seamless, and
// the recorder writes files the reader accepts.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rcvsim/audio/wav.h"

namespace fs = std::filesystem;
using namespace rcvsim;

namespace {

const char* const kSounds[] = {"engine_loop.wav",    "track_rumble_loop.wav", "impact.wav",
                               "break_glass.wav",    "break_wood.wav",        "break_brick.wav",
                               "break_concrete.wav", "rope_taut.wav",         "attach.wav",
                               "release.wav",        "gear_shift.wav"};

fs::path freshTempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rcvsim_audio_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<char> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path committed(const char* name) {
  return fs::path(RCVSIM_SOURCE_DIR) / "assets/sounds" / name;
}

}  // namespace

TEST(SoundGen, RegeneratesTheCommittedFilesByteForByte) {
  const fs::path dir = freshTempDir("regen");
  const std::string cmd = std::string(RCVSIM_SOUNDGEN) + " " + dir.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* name : kSounds) {
    const std::vector<char> fresh = bytesOf(dir / name);
    ASSERT_FALSE(fresh.empty()) << name << " was not generated";
    EXPECT_TRUE(fresh == bytesOf(committed(name)))
        << name << " differs from the committed one: regenerate assets/sounds "
        << "(cmake --build <dir> --target rcvsim-regen-sounds)";
  }
  fs::remove_all(dir);
}

TEST(SoundGen, EverySoundIsAudibleAndUnclipped) {
  for (const char* name : kSounds) {
    Result<WavData> wav = readWav(committed(name).string());
    ASSERT_TRUE(wav.ok()) << wav.describeErrors();
    EXPECT_EQ(wav->sample_rate, 44100) << name;
    int peak = 0;
    for (int16_t s : wav->samples) peak = std::max(peak, std::abs(static_cast<int>(s)));
    EXPECT_GT(peak, 10000) << name;
    EXPECT_LT(peak, 32000) << name;
  }
}

// a seam is heard as a click: across it the waveform must bend no more than it does inside the
// loop (second difference, which a cut through low-frequency rumble still shows)
TEST(SoundGen, LoopsAreSeamless) {
  for (const char* name : {"engine_loop.wav", "track_rumble_loop.wav"}) {
    Result<WavData> wav = readWav(committed(name).string());
    ASSERT_TRUE(wav.ok()) << wav.describeErrors();
    const std::vector<int16_t>& s = wav->samples;
    const size_t n = s.size();
    auto bend = [&](size_t i) {  // |second difference| at i, wrapping around the loop
      return std::abs(s[(i + 1) % n] - 2.0 * s[i] + s[(i + n - 1) % n]);
    };
    double mean_bend = 0.0;
    for (size_t i = 0; i < n; ++i) mean_bend += bend(i);
    mean_bend /= static_cast<double>(n);
    const double seam = std::max(bend(0), bend(n - 1));
    EXPECT_LT(seam, 3.0 * mean_bend)
        << name << ": bend at the seam " << seam << " vs mean " << mean_bend;
  }
}

TEST(Wav, RecorderWritesWhatTheReaderReads) {
  const fs::path dir = freshTempDir("recorder");
  const std::string path = (dir / "heard.wav").string();
  const std::vector<int16_t> a = {1, -2, 300, -32768};
  const std::vector<int16_t> b = {32767, 0, 7};
  {
    Result<std::unique_ptr<WavRecorder>> rec = WavRecorder::open(path, 22050);
    ASSERT_TRUE(rec.ok()) << rec.describeErrors();
    ASSERT_TRUE(rec.value()->append(a).ok());
    ASSERT_TRUE(rec.value()->append(b).ok());
    EXPECT_EQ(rec.value()->frames(), 7u);
  }  // the destructor finishes the file
  Result<WavData> wav = readWav(path);
  ASSERT_TRUE(wav.ok()) << wav.describeErrors();
  EXPECT_EQ(wav->sample_rate, 22050);
  std::vector<int16_t> all = a;
  all.insert(all.end(), b.begin(), b.end());
  EXPECT_EQ(wav->samples, all);
  fs::remove_all(dir);
}

TEST(Wav, RejectsFilesThatAreNot16BitMonoPcm) {
  const fs::path dir = freshTempDir("reject");
  const std::string garbage = (dir / "garbage.wav").string();
  std::ofstream(garbage) << "this is not a wav";
  Result<WavData> bad = readWav(garbage);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.describeErrors().find("garbage.wav"), std::string::npos) << bad.describeErrors();

  // a valid header claiming more data than the file holds
  std::vector<uint8_t> bytes = encodeWav(std::vector<int16_t>(100, 5), 44100);
  bytes.resize(bytes.size() - 50);
  const std::string truncated = (dir / "truncated.wav").string();
  std::ofstream(truncated, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  EXPECT_FALSE(readWav(truncated).ok());
  EXPECT_FALSE(readWav((dir / "missing.wav").string()).ok());
  fs::remove_all(dir);
}
