#include <gtest/gtest.h>

#include <filesystem>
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
  r.scenario_folder = "yard";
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
  EXPECT_EQ(parsed->scenario_folder, "yard");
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

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_recording_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// the folder line of a recording's text
std::string folderLine(const std::string& text) {
  const size_t at = text.find("\nfolder ") + 8;
  return text.substr(at, text.find('\n', at) - at);
}

TEST(Recording, TheScenarioFolderIsWrittenRelativeToTheRecording) {
  const fs::path dir = scratch("relative");
  fs::create_directories(dir / "runs" / "scenario");
  Recording r = sample();
  for (const auto& [folder, line] :
       {std::pair<fs::path, std::string>{dir / "runs" / "scenario", "scenario"},
        {dir / "runs", "."},
        // outside the recording's folder: its own files must lie beside it to replay
        {dir / "elsewhere", "."},
        {"/etc", "."}}) {
    r.scenario_folder = folder.string();
    ASSERT_TRUE(writeRecording((dir / "runs" / "run.rec").string(), r).ok());
    std::ifstream in(dir / "runs" / "run.rec");
    const std::string text(std::istreambuf_iterator<char>(in), {});
    EXPECT_EQ(folderLine(text), line) << folder;
    Result<Recording> back = readRecording((dir / "runs" / "run.rec").string());
    ASSERT_TRUE(back.ok()) << back.describeErrors();
  }
}

TEST(Recording, AnAbsoluteOrEscapingFolderIsRefusedAtItsLine) {
  const std::string text = formatRecording(sample());
  for (const char* folder : {"/etc", "..", "../..", "yard/../../etc", ""}) {
    Result<Recording> r = parseRecording(
        edited(text, "folder yard\n", std::string("folder ") + folder + "\n"), "f.rec");
    ASSERT_FALSE(r.ok()) << folder;
    EXPECT_EQ(r.errors()[0].field, "folder") << folder;
    EXPECT_EQ(r.errors()[0].line, 6) << folder;
  }
}

TEST(Recording, TheScenarioFolderResolvesInsideTheRecordingsFolderOrTheAssets) {
  const fs::path dir = scratch("resolve"), assets = dir / "assets";
  fs::create_directories(dir / "runs" / "own");
  fs::create_directories(assets / "terrain");
  Recording r = sample();
  const std::string path = (dir / "runs" / "run.rec").string();
  const auto resolved = [&](const std::string& folder) {
    r.scenario_folder = folder;
    return recordingScenarioFolder(r, path, assets.string());
  };
  EXPECT_EQ(resolved(".").value(), (dir / "runs").string());
  EXPECT_EQ(resolved("own").value(), (dir / "runs" / "own").string());
  EXPECT_EQ(resolved("terrain").value(), (assets / "terrain").string());
  // a folder not kept with the recording: its files are looked for beside it
  EXPECT_EQ(resolved("gone").value(), (dir / "runs").string());
  // a link in the recording's folder out of both is refused at the folder line
  fs::create_directory_symlink("/etc", dir / "runs" / "etc");
  Result<std::string> out = resolved("etc");
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.errors()[0].line, 6);
  EXPECT_EQ(out.errors()[0].field, "folder");
}

TEST(Recording, ButtonsAndStepsOutsideTheirRangeAreRefusedNotWrapped) {
  const std::string text = formatRecording(sample());
  // the frame at step 20 presses next_camera (buttons 1)
  const size_t at = text.find("\n20 ");
  ASSERT_NE(at, std::string::npos);
  const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  ASSERT_EQ(line.back(), '1') << line;
  const std::string head = line.substr(0, line.size() - 1);
  for (const std::string& bad :
       {head + "4294967296", head + "-1", head + "4294967295", head + "1024", head + "1 2",
        head + "0x1", head + " 1", "-20" + line.substr(2),
        line.substr(0, 3) + "nan" + line.substr(line.find(' ', 3))}) {
    Result<Recording> r = parseRecording(edited(text, line, bad), "b.rec");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.errors()[0].field, "frame") << bad;
    EXPECT_GT(r.errors()[0].line, 8) << bad;
  }
}

TEST(Recording, WindowsLineEndingsAreRefusedSayingSo) {
  std::string text;
  for (const char c : formatRecording(sample())) c == '\n' ? text += "\r\n" : text += c;
  Result<Recording> r = parseRecording(text, "crlf.rec");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors()[0].message.find("Windows line endings"), std::string::npos)
      << r.describeErrors();
}

TEST(Recording, AScenarioNameThatIsNoFileNameIsRefused) {
  const std::string text = formatRecording(sample());
  for (const std::string& name :
       {std::string(300, 'y') + ".toml", std::string("a/b.toml"), std::string("a\tb.toml")}) {
    Result<Recording> r =
        parseRecording(edited(text, "scenario yard.toml\n", "scenario " + name + "\n"), "n.rec");
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.errors()[0].field, "scenario") << name;
    EXPECT_LT(r.errors()[0].describe().size(), 300u);
  }
}

// `count` link lines at step 0, after the frames
std::string withLinkLines(size_t count) {
  const std::string text = formatRecording(sample());
  const size_t end = text.rfind("\nend ") + 1;
  std::string lines;
  for (size_t i = 0; i < count; ++i) lines += "link 0 1 120 20 25 4000000 0 2000 0.5 0 1 1\n";
  return edited(text.substr(0, end) + lines + text.substr(end), "seed 42", "seed 42");
}

TEST(Recording, CommandsPastTheLimitAreRefusedAtTheFirstOneOver) {
  // the issue's 250 MB of link lines took 5.1 GB to replay: a day of an instructor's changes,
  // one a second, is 86 400
  const size_t limit = RecordingLimits{}.max_commands;
  EXPECT_EQ(limit, 100000u);
  Result<Recording> over = parseRecording(withLinkLines(limit + 1), "links.rec");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.errors()[0].field, "link");
  EXPECT_NE(over.errors()[0].message.find("more than 100000 instructor's commands"),
            std::string::npos)
      << over.describeErrors();
  Result<Recording> within = parseRecording(withLinkLines(1000), "links.rec");
  ASSERT_TRUE(within.ok()) << within.describeErrors();
  EXPECT_EQ(within->commands.size(), 1000u);
}

TEST(Recording, ParsedEntriesAreStoredWithoutSlack) {
  // a vector grown by doubling holds up to twice what it needs, and three times while it moves
  Result<Recording> parsed = parseRecording(withLinkLines(3000), "exact.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  EXPECT_EQ(parsed->changes.capacity(), parsed->changes.size());
  EXPECT_EQ(parsed->commands.capacity(), parsed->commands.size());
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

TEST(Autopilot, ACommandWithoutItsTimeIsRefused) {
  Result<ScriptedAutopilot> script = ScriptedAutopilot::parse(
      "[[command]]\nat = 0\nthrottle = 1\n[[command]]\nsteering = 0.5\n", "no_at.toml");
  ASSERT_FALSE(script.ok());
  EXPECT_EQ(script.errors()[0].field, "command[1].at");
  EXPECT_EQ(script.errors()[0].line, 4);
  EXPECT_NE(script.errors()[0].message.find("missing required key `at`"), std::string::npos);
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

TEST(Recording, KeepsTheChassisPathToATenthOfAMillimetre) {
  Recording original = sample();
  original.path = {{0.0, 0.0}, {1.23456, -7.5}, {12.0001, 3.99996}};
  Result<Recording> parsed = parseRecording(formatRecording(original), "mem.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  ASSERT_EQ(parsed->path.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_LT((parsed->path[i] - original.path[i]).norm(), 1e-4) << i;
}

// a recording with one path sample, that sample's line rewritten by hand
std::string withPathLine(const std::string& line) {
  Recording r = sample();
  r.path = {{1, 2}};
  return edited(formatRecording(r), "path 1.0000 2.0000\n", line + "\n");
}

TEST(Recording, ABadPathSampleIsAnErrorAtItsLine) {
  for (const std::string line : {"path 1", "path nan 2", "path 1 2e9", "path 1 2 3"}) {
    Result<Recording> parsed = parseRecording(withPathLine(line), "path.rec");
    ASSERT_FALSE(parsed.ok()) << line;
    EXPECT_EQ(parsed.errors()[0].field, "path") << line;
    EXPECT_GT(parsed.errors()[0].line, 5) << line;
  }
  Recording r = sample();
  r.path.assign(size_t(double(r.frame_count) / (r.step_hz * 0.1)) + 5, {1, 2});
  Result<Recording> crowded = parseRecording(formatRecording(r), "crowded.rec");
  ASSERT_FALSE(crowded.ok());
  EXPECT_NE(crowded.errors()[0].message.find("more samples than"), std::string::npos);
}

}  // namespace
}  // namespace rcvsim
