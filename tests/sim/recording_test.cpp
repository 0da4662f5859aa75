#include <gtest/gtest.h>

#include <fstream>

#include "rcvsim/core/hash.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {
namespace {

std::vector<ControlFrame> sampleFrames() {
  std::vector<ControlFrame> frames;
  for (int i = 0; i < 100; ++i) {
    ControlFrame f;
    f.throttle = i < 50 ? 1.0f : 0.3333333f;
    f.steering = i % 10 == 0 ? -0.1f : 0.7f;
    f.gear = i > 80 ? Gear::Low : Gear::Normal;
    f.handbrake = i > 95;
    f.buttons = i == 20 ? uint32_t(kButtonNextCamera) : 0u;
    frames.push_back(f);
  }
  return frames;
}

Recording sample() {
  Recording r;
  r.seed = 42;
  r.step_hz = 240;
  r.scenario_name = "yard.toml";
  r.scenario_folder = "/nowhere";
  r.scenario_text = "name = \"yard\"\n# a line\n";
  r.vehicle_text = "name = \"v\"\n";
  for (const ControlFrame& f : sampleFrames()) r.append(f);
  r.final_hash = 0x0123456789abcdefull;
  return r;
}

// what a replay feeds the simulation, step by step
std::vector<ControlFrame> played(const Recording& r) {
  ReplayAutopilot replay(r);
  std::vector<ControlFrame> frames;
  for (uint64_t i = 0; i < r.frame_count; ++i) frames.push_back(replay.next(0));
  return frames;
}

TEST(Recording, RoundTripsEveryFrameAndTheEmbeddedFilesBitExactly) {
  const Recording original = sample();
  EXPECT_LT(original.changes.size(), 40u) << "only the changes are kept";
  Result<Recording> parsed = parseRecording(formatRecording(original), "mem.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  EXPECT_EQ(parsed->seed, 42u);
  EXPECT_EQ(parsed->final_hash, original.final_hash);
  EXPECT_EQ(parsed->scenario_text, original.scenario_text);
  EXPECT_EQ(parsed->vehicle_text, original.vehicle_text);
  EXPECT_EQ(parsed->scenario_folder, "/nowhere");
  EXPECT_EQ(parsed->changes, original.changes);
  const std::vector<ControlFrame> frames = sampleFrames(), replayed = played(parsed.value());
  ASSERT_EQ(replayed.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(replayed[i], frames[i]) << i;
}

TEST(Recording, TruncatedFileIsAnErrorWithItsName) {
  std::string text = formatRecording(sample());
  text.resize(text.rfind("end "));
  Result<Recording> parsed = parseRecording(text, "cut.rec");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.errors()[0].file, "cut.rec");
  EXPECT_NE(parsed.errors()[0].message.find("truncated"), std::string::npos);
}

TEST(Recording, AlteredFrameFailsTheChecksum) {
  std::string text = formatRecording(sample());
  const size_t at = text.find("\n50 0.3");
  ASSERT_NE(at, std::string::npos);
  text[at + 6] = '4';  // throttle 0.33 -> 0.43, a valid value: only the checksum can tell
  Result<Recording> parsed = parseRecording(text, "bad.rec");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.errors()[0].message.find("checksum"), std::string::npos);
}

// rewrites one header line and the checksum, as a careful hand edit would
std::string edited(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  const size_t end = text.rfind("\nend ");
  StateHasher hasher;
  hasher.addBytes(text.data(), end + 1);
  const std::string hash = text.substr(end + 5, 16);
  return text.substr(0, end + 1) + "end " + hash + " " + hashToHex(hasher.value()) + "\n";
}

TEST(Recording, AHugeFrameCountCostsNothingAndPastADayIsRefused) {
  // 20 million steps (23 h) of one held frame: nothing is expanded, so it reads at once
  const std::string text = formatRecording(sample());
  Result<Recording> many = parseRecording(edited(text, "frames 100\n", "frames 20000000\n"), "m");
  ASSERT_TRUE(many.ok()) << many.describeErrors();
  EXPECT_EQ(many->frame_count, 20000000u);
  EXPECT_LT(many->changes.size(), 40u);
  // the reviewer's hand edit: 99 999 999 steps at 240 Hz are 116 h
  Result<Recording> too_many =
      parseRecording(edited(text, "frames 100\n", "frames 99999999\n"), "far.rec");
  ASSERT_FALSE(too_many.ok());
  EXPECT_EQ(too_many.errors()[0].field, "frames");
}

TEST(Recording, AStepRateTheSimulatorRefusesIsRefused) {
  const std::string text = formatRecording(sample());
  for (const char* hz : {"1", "5", "29", "2001", "nan"}) {
    Result<Recording> r =
        parseRecording(edited(text, "step_hz 240\n", std::string("step_hz ") + hz + "\n"), "r");
    ASSERT_FALSE(r.ok()) << hz;
    EXPECT_EQ(r.errors()[0].field, "step_hz") << hz;
  }
}

TEST(Recording, AnEmbeddedFileLongerThanTheRecordingIsRefusedBeforeItIsRead) {
  const std::string text = formatRecording(sample());
  for (const char* bytes : {"scenario_bytes 99999999999\n", "scenario_bytes 3000\n"}) {
    Result<Recording> r = parseRecording(edited(text, "scenario_bytes 23\n", bytes), "e.rec");
    ASSERT_FALSE(r.ok()) << bytes;
    EXPECT_EQ(r.errors()[0].field, "scenario_bytes") << r.describeErrors();
  }
}

TEST(Recording, GarbageAndOldFilesAreErrors) {
  for (const std::string text : {"", "hello\n", "rcvsim-recording 2\nseed x\n",
                                 "rcvsim-recording 1\nseed 1\nstep_hz 240\nworld default\n"}) {
    Result<Recording> parsed = parseRecording(text, "junk.rec");
    EXPECT_FALSE(parsed.ok()) << text;
  }
  Result<Recording> old = parseRecording("rcvsim-recording 1\nseed 1\n", "old.rec");
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.errors()[0].message.find("record it again"), std::string::npos);
  // steps out of order, though the checksum is right
  const std::string text = formatRecording(sample());
  Result<Recording> order = parseRecording(edited(text, "\n50 ", "\n5 "), "order.rec");
  ASSERT_FALSE(order.ok());
  EXPECT_GT(order.errors()[0].line, 8);
  EXPECT_FALSE(readRecording("/nonexistent/x.rec").ok());
}

TEST(Recording, ReplayReproducesTheStateHash) {
  SimulationDef def;
  def.world = defaultWorld();
  FlipFlopAutopilot driver;
  Recording r;
  {
    auto sim = Simulation::create(def);
    while (sim.value()->time() < 5) {
      const ControlFrame frame = driver.next(sim.value()->time());
      r.append(frame);
      sim.value()->step(frame);
    }
    r.final_hash = sim.value()->stateHash();
  }
  const std::string path = testing::TempDir() + "/replay.rec";
  ASSERT_TRUE(writeRecording(path, r).ok());
  Result<Recording> loaded = readRecording(path);
  ASSERT_TRUE(loaded.ok()) << loaded.describeErrors();
  auto sim = Simulation::create(def);
  ReplayAutopilot replay(loaded.value());
  for (uint64_t i = 0; i < loaded->frame_count; ++i) sim.value()->step(replay.next(0));
  EXPECT_EQ(sim.value()->stateHash(), r.final_hash);
}

TEST(Autopilot, FlipFlopTurnsRightPeriodically) {
  FlipFlopSettings settings;
  FlipFlopAutopilot pilot(settings);
  EXPECT_EQ(pilot.next(0.0).steering, 0.0f);
  EXPECT_GT(pilot.next(settings.forward_seconds + 0.1).steering, 0.0f);
  EXPECT_EQ(pilot.next(settings.forward_seconds + settings.turn_seconds + 0.1).steering, 0.0f);
  EXPECT_EQ(pilot.next(1.0).throttle, settings.throttle);
}

TEST(Autopilot, ScriptHoldsValuesAndPressesButtonsOnce) {
  Result<ScriptedAutopilot> script = ScriptedAutopilot::parse(R"(
[[command]]
at = 0.0
throttle = 1.0
[[command]]
at = 1.0
steering = -0.5
gear = "low"
press = "tow"
[[command]]
at = 2.0
handbrake = true
throttle = 0
)",
                                                              "script.toml");
  ASSERT_TRUE(script.ok()) << script.describeErrors();
  ScriptedAutopilot& pilot = script.value();
  EXPECT_EQ(pilot.next(0.5).throttle, 1.0f);
  const ControlFrame at_one = pilot.next(1.0);
  EXPECT_EQ(at_one.steering, -0.5f);
  EXPECT_EQ(at_one.gear, Gear::Low);
  EXPECT_EQ(at_one.buttons, uint32_t(kButtonTow));
  EXPECT_EQ(at_one.throttle, 1.0f);
  EXPECT_EQ(pilot.next(1.5).buttons, 0u);
  const ControlFrame at_two = pilot.next(2.0);
  EXPECT_TRUE(at_two.handbrake);
  EXPECT_EQ(at_two.throttle, 0.0f);
  EXPECT_EQ(at_two.steering, -0.5f);
}

TEST(Autopilot, BadScriptNamesLineAndField) {
  Result<ScriptedAutopilot> script = ScriptedAutopilot::parse(
      "[[command]]\nat = 0\nthrotle = 1\n[[command]]\nat = 1\nsteering = 3\n", "bad.toml");
  ASSERT_FALSE(script.ok());
  ASSERT_EQ(script.errors().size(), 2u) << script.describeErrors();
  EXPECT_EQ(script.errors()[0].field, "command[0].throtle");
  EXPECT_NE(script.errors()[0].message.find("throttle"), std::string::npos);
  EXPECT_EQ(script.errors()[1].line, 6);
  EXPECT_EQ(script.errors()[1].field, "command[1].steering");
}

}  // namespace
}  // namespace rcvsim
