// The record a window session leaves, driven as a trainee drives it under Xvfb: every attempt
// keeps its own report, scored as `rcvsim score` scores its recording; the driving keys choose
// nothing on a screen that appears under them; a reset over the radio link counts once.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/render/image.h"
#include "training_session.h"
#include "window_driver.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test::frames;
using test::framesUntil;
using test::key;
using test::tap;

// a level field: a goal 5 m ahead of the spawn (which faces +x) and a zone to keep out of 4 m
// behind it
constexpr const char* kYard = R"(name = "Attempts yard"
description = "Drive forward into the zone ahead; keep out of the zone behind."
time_limit_s = 120
seed = 3

[terrain.procedural]
columns = 129
rows = 129
amplitude = 0.0


[[objectives]]
kind = "reach_zone"
description = "Drive into the zone ahead."
zone = { x = 6.5, y = 0.0, radius = 1.5 }

[[objectives]]
kind = "avoid_zone"
description = "Keep out of the zone behind."
zone = { x = -6.0, y = 0.0, radius = 1.5 }
)";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_attempts_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

AppOptions windowOptions(const fs::path& dir, const std::string& scenario = kYard) {
  std::ofstream(dir / "yard.toml") << scenario;
  AppOptions o;
  o.scenario_path = (dir / "yard.toml").string();
  o.report_dir = (dir / "attempt").string();
  o.width = 960;
  o.height = 540;
  o.mute = true;
  o.quiet = true;
  return o;
}

Json readJson(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in, nullptr, false);
}

// menu keys a frame apart, as a trainee presses them
void menuPresses(TrainingSession& s, std::initializer_list<SDL_Scancode> keys) {
  for (SDL_Scancode code : keys) {
    tap(code);
    frames(s, 1);
  }
}

int rcvsim(const std::string& args, std::string* output) {
  FILE* pipe = popen((RCVSIM_APP " " + args + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) *output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(WindowAttempts, ThreeAttemptsLeaveThreeReportsScoredAsTheirRecordingsAre) {
  const fs::path dir = scratch("three");
  auto made = TrainingSession::create(windowOptions(dir), findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();

  // 1: forward into the goal
  ASSERT_TRUE(test::startDriving(s));
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Ended; }, 60));
  key(SDL_SCANCODE_W, false);
  frames(s, 3);
  ASSERT_EQ(s.endedAttempts().size(), 1u);
  // the end screen's figures are the attempt's tally, the report's too
  const RunTally shown = s.attempt().tally();
  tap(SDL_SCANCODE_RETURN);  // Restart, the first entry
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.restarts() == 1; }, 10));

  // 2: a second into it, then restarted from the pause menu: abandoned
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 1.0; }, 20));
  key(SDL_SCANCODE_W, false);
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  tap(SDL_SCANCODE_DOWN);
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.restarts() == 2; }, 10));

  // 3: backwards through the wall into the zone behind: a failure
  key(SDL_SCANCODE_S, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Ended; }, 60));
  key(SDL_SCANCODE_S, false);
  frames(s, 3);
  const int exit = s.finish(findAppPaths());
  EXPECT_EQ(exit, 3);

  const std::vector<std::string> expected = {"success", "abandoned", "failure"};
  ASSERT_EQ(s.endedAttempts().size(), 3u);
  std::string recordings;
  for (size_t i = 0; i < 3; ++i) {
    const EndedAttempt& a = s.endedAttempts()[i];
    EXPECT_EQ(a.result, expected[i]);
    std::string folder = "attempt";  // then attempt-2, attempt-3
    if (i > 0) folder += '-', folder += std::to_string(i + 1);
    EXPECT_EQ(a.report_folder, (dir / folder).string());
    const Json report = readJson(fs::path(a.report_folder) / "report.json");
    ASSERT_TRUE(report.is_object()) << a.report_folder;
    EXPECT_EQ(report["result"], expected[i]);
    EXPECT_EQ(report["attempt"], int(i + 1));
    for (const Json& e : report["events"]) EXPECT_TRUE(e.contains("source")) << e.dump();
    recordings += " " + (fs::path(a.report_folder) / "run.rec").string();
  }
  const Json first = readJson(dir / "attempt" / "report.json");
  EXPECT_EQ(first["tally"]["impacts"], shown.impacts);
  EXPECT_EQ(first["tally"]["resets"], shown.resets);

  // each recording scores as its attempt did
  std::string output;
  ASSERT_EQ(rcvsim("score --out " + (dir / "scores").string() + recordings, &output), 0) << output;
  const Json scores = readJson(dir / "scores.json");
  ASSERT_EQ(scores["runs"].size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Json report = readJson(fs::path(s.endedAttempts()[i].report_folder) / "report.json");
    EXPECT_EQ(scores["runs"][i]["score"], report["score"]) << expected[i];
    EXPECT_EQ(scores["runs"][i]["tally"], report["tally"]) << expected[i];
    EXPECT_EQ(scores["runs"][i]["metrics"]["impacts"], report["tally"]["impacts"]) << expected[i];
  }
}

TEST(WindowAttempts, TheInstructorsNotesTypedAtTheEndScreenGoWithTheAttempt) {
  const fs::path dir = scratch("notes");
  AppOptions options = windowOptions(dir);
  options.trainee = "Ana";
  options.records = (dir / "records.db").string();
  auto made = TrainingSession::create(options, findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  ASSERT_TRUE(test::startDriving(s));
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Ended; }, 60));
  key(SDL_SCANCODE_W, false);
  frames(s, 3);
  // Restart, Review, the notes, Quit
  menuPresses(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_RETURN});
  ASSERT_TRUE(s.screens().training()->typingNotes());
  test::type("Stopped well; ");
  test::type("watch the rear camera.");
  frames(s, 1);
  // the menu keys type, they do not walk the menu or quit: S, Down and Escape leave it open
  tap(SDL_SCANCODE_S);
  tap(SDL_SCANCODE_BACKSPACE);
  test::type(".");
  frames(s, 2);
  ASSERT_TRUE(s.screens().training()->typingNotes());
  tap(SDL_SCANCODE_RETURN);
  frames(s, 2);
  EXPECT_FALSE(s.screens().training()->typingNotes());
  EXPECT_EQ(s.phase(), SessionPhase::Ended);
  const std::string notes = "Stopped well; watch the rear camera.";
  EXPECT_EQ(s.attempt().notes(), notes);
  const Json report = readJson(fs::path(s.attempt().reportFolder()) / "report.json");
  EXPECT_EQ(report["notes"], notes);
  Result<std::vector<AttemptRecord>> kept = s.trainee().records->attempts({});
  ASSERT_TRUE(kept.ok()) << kept.describeErrors();
  ASSERT_EQ(kept->size(), 1u);
  EXPECT_EQ(kept->front().notes, notes);
  EXPECT_EQ(kept->front().id, report["attempt_id"]);
  // opened again and left with Escape: kept as they were
  menuPresses(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_RETURN});
  ASSERT_TRUE(s.screens().training()->typingNotes());
  test::type(" And more.");
  tap(SDL_SCANCODE_ESCAPE);
  frames(s, 2);
  EXPECT_FALSE(s.screens().training()->typingNotes());
  EXPECT_EQ(s.attempt().notes(), notes);
}

TEST(WindowAttempts, TheDrivingKeysChooseNothingOnAScreenThatAppearsUnderThem) {
  const fs::path dir = scratch("keys");
  auto made = TrainingSession::create(windowOptions(dir), findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  ASSERT_TRUE(test::startDriving(s));
  // W held into the goal and on, its auto-repeat coming as the end screen appears
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Ended; }, 60));
  for (int i = 0; i < 12; ++i) {
    key(SDL_SCANCODE_W, true, true);
    frames(s, 2);
  }
  // Space, the handbrake, tapped: it never confirms
  for (int i = 0; i < 4; ++i) {
    tap(SDL_SCANCODE_SPACE);
    frames(s, 2);
  }
  EXPECT_EQ(s.phase(), SessionPhase::Ended);
  EXPECT_EQ(s.restarts(), 0);
  key(SDL_SCANCODE_W, false);
  // Enter chooses the first entry still: the held W walked no menu
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.restarts() == 1; }, 10))
      << "Enter did not restart: the selection moved";
  // the pause menu opens on its first entry, even after a reset chosen further down
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  menuPresses(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_RETURN});  // reset the vehicle
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  tap(SDL_SCANCODE_RETURN);  // the first entry: resume
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  EXPECT_EQ(s.restarts(), 1);
}

TEST(WindowAttempts, AResetChosenOverTheRadioLinkResetsOnce) {
  const fs::path dir = scratch("link");
  AppOptions options = windowOptions(dir, std::string(kYard) +
                                              "\n[link]\nkind = \"digital\"\nlatency_ms = 150\n"
                                              "station = [-20.0, 0.0, 3.0]\n");
  auto made = TrainingSession::create(options, findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  ASSERT_TRUE(test::startDriving(s));
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 2.5; }, 20));
  key(SDL_SCANCODE_W, false);
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  menuPresses(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_RETURN});  // reset the vehicle
  const double reset_at = s.simulation().time();
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > reset_at + 1.0; }, 20));
  EXPECT_EQ(s.finish(findAppPaths()), 5);
  const Json report = readJson(dir / "attempt" / "report.json");
  ASSERT_TRUE(report.is_object());
  int resets = 0;
  for (const Json& e : report["events"]) resets += e["kind"] == "vehicle_reset";
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(report["metrics"]["resets"], 1);
  EXPECT_EQ(report["result"], "stopped");
}

// white pixels in a region: the screens' large titles
int whitePixels(const Image& image, int x0, int y0, int w, int h) {
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = &image.rgba[size_t(y * image.width + x) * 4];
      count += p[0] > 245 && p[1] > 245 && p[2] > 245;
    }
  return count;
}

TEST(WindowAttempts, ThePauseMenuShowsTheBriefingAgain) {
  const fs::path dir = scratch("briefing");
  auto made = TrainingSession::create(windowOptions(dir), findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  ASSERT_TRUE(test::startDriving(s));
  frames(s, 3);
  const Image driving = test::shot(s, "rcvsim_attempts_driving.png");
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  // Resume, Restart, Reset, the briefing: the fourth entry
  menuPresses(s, {SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_DOWN, SDL_SCANCODE_RETURN});
  frames(s, 3);
  const Image briefing = test::shot(s, "rcvsim_attempts_briefing_again.png");
  // the scenario's name in large white letters over the upper middle, still paused
  const int w = briefing.width, h = briefing.height;
  EXPECT_GT(whitePixels(briefing, w / 8, h / 6, w / 2, h / 6),
            whitePixels(driving, w / 8, h / 6, w / 2, h / 6) + 300);
  EXPECT_EQ(s.phase(), SessionPhase::Paused);
  // its one entry goes back to the pause menu, which opens on Resume again
  menuPresses(s, {SDL_SCANCODE_RETURN});
  EXPECT_EQ(s.phase(), SessionPhase::Paused);
  menuPresses(s, {SDL_SCANCODE_RETURN});
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  EXPECT_EQ(s.restarts(), 0);
}

}  // namespace
}  // namespace rcvsim
