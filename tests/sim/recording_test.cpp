#include <gtest/gtest.h>

#include <fstream>

#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {
namespace {

Recording sample() {
  Recording r;
  r.seed = 42;
  r.step_hz = 240;
  for (int i = 0; i < 100; ++i) {
    ControlFrame f;
    f.throttle = i < 50 ? 1.0f : 0.3333333f;
    f.steering = i % 10 == 0 ? -0.1f : 0.7f;
    f.gear = i > 80 ? Gear::Low : Gear::Normal;
    f.handbrake = i > 95;
    f.buttons = i == 20 ? uint32_t(kButtonNextCamera) : 0u;
    r.frames.push_back(f);
  }
  r.final_hash = 0x0123456789abcdefull;
  return r;
}

TEST(Recording, RoundTripsEveryFrameBitExactly) {
  const Recording original = sample();
  Result<Recording> parsed = parseRecording(formatRecording(original), "mem.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  EXPECT_EQ(parsed->seed, 42u);
  EXPECT_EQ(parsed->final_hash, original.final_hash);
  ASSERT_EQ(parsed->frames.size(), original.frames.size());
  for (size_t i = 0; i < original.frames.size(); ++i)
    EXPECT_EQ(parsed->frames[i], original.frames[i]) << i;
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

TEST(Recording, GarbageAndEmptyFilesAreErrors) {
  for (const std::string text :
       {"", "hello\n", "rcvsim-recording 1\nseed x\n",
        "rcvsim-recording 1\nseed 1\nstep_hz 240\nworld default\nvehicle -\n"
        "frames 5\n3 1 0 0 0 0\n1 1 0 0 0 0\nend 0 0\n"}) {
    Result<Recording> parsed = parseRecording(text, "junk.rec");
    EXPECT_FALSE(parsed.ok()) << text;
    if (!parsed.ok()) {
      EXPECT_GT(parsed.errors()[0].line, 0) << parsed.describeErrors();
    }
  }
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
      r.frames.push_back(driver.next(sim.value()->time()));
      sim.value()->step(r.frames.back());
    }
    r.final_hash = sim.value()->stateHash();
  }
  const std::string path = testing::TempDir() + "/replay.rec";
  ASSERT_TRUE(writeRecording(path, r).ok());
  Result<Recording> loaded = readRecording(path);
  ASSERT_TRUE(loaded.ok()) << loaded.describeErrors();
  auto sim = Simulation::create(def);
  for (const ControlFrame& f : loaded->frames) sim.value()->step(f);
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
