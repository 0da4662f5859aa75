// The training session in a real window (under Xvfb), driven as a trainee drives it: synthetic SDL
// key events between frames, the screens read back from the frame the window shows. Briefing,
// start, drive, pause, restart, drive into the goal, the end screen, quit; and a pause that does
// not change where the run goes.
#include <SDL.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/hud/objective_colours.h"
#include "rcvsim/render/image.h"
#include "rcvsim/sim/recording.h"
#include "review.h"
#include "training_session.h"
#include "window_driver.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::frames;
using test::framesUntil;
using test::key;
using test::shot;
using test::tap;

constexpr int kWidth = 960;
constexpr int kHeight = 540;
// ImGui's default colour of an active button: the menus' selected entry
constexpr uint32_t kSelectedButton = 0xfffa870fu;  // (15, 135, 250)

// a level field with one goal 5 m ahead of the spawn, which faces +x
constexpr const char* kGoalAhead = R"(name = "Window yard"
description = "Drive forward into the zone ahead."
time_limit_s = 120
seed = 3

[terrain.procedural]
columns = 129
rows = 129
amplitude = 0.0

[[objectives]]
kind = "reach_zone"
description = "Park in the zone ahead."
zone = { x = 6.5, y = 0.0, radius = 1.5 }
)";

fs::path writeScenario() {
  const fs::path dir = fs::path(testing::TempDir()) / "rcvsim_window_session";
  fs::create_directories(dir);
  const fs::path file = dir / "goal_ahead.toml";
  std::ofstream(file) << kGoalAhead;
  return file;
}

// pixels of `image` in `r` within `tolerance` of `rgba` in every channel
int countColour(const Image& image, int x0, int y0, int w, int h, uint32_t rgba,
                int tolerance = 10) {
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = &image.rgba[size_t(y * image.width + x) * 4];
      bool near = true;
      for (int c = 0; c < 3; ++c)
        near &= std::abs(int(p[c]) - int((rgba >> (8 * c)) & 0xff)) <= tolerance;
      count += near;
    }
  return count;
}

// pixels of the current goal's amber (ring, beacon) in the region, lit or shaded
int countAmber(const Image& image, int x0, int y0, int w, int h) {
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = &image.rgba[size_t(y * image.width + x) * 4];
      count += p[0] > 170 && p[1] > 110 && p[1] < 215 && p[2] < 100 && p[0] > p[1] + 30;
    }
  return count;
}

// mean brightness of a region, 0..255
double brightness(const Image& image, int x0, int y0, int w, int h) {
  double sum = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = &image.rgba[size_t(y * image.width + x) * 4];
      sum += (p[0] + p[1] + p[2]) / 3.0;
    }
  return sum / (w * h);
}

AppOptions windowOptions(const fs::path& scenario) {
  AppOptions o;
  o.scenario_path = scenario.string();
  o.width = kWidth;
  o.height = kHeight;
  o.mute = true;
  o.quiet = true;
  return o;
}

TEST(WindowSession, BriefingDrivePauseRestartSuccessAndQuit) {
  auto made = TrainingSession::create(windowOptions(writeScenario()), findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();

  // briefing: the scenario is presented over a darkened view, and nothing moves
  ASSERT_EQ(s.phase(), SessionPhase::Briefing);
  frames(s, 3);
  const Image briefing = shot(s, "rcvsim_window_briefing.png");
  EXPECT_EQ(s.simulation().stepCount(), 0u);
  // a panel over the middle: the name in large white letters, and the Start button selected
  // (ImGui's active-button blue) in its lower half
  EXPECT_GT(countColour(briefing, kWidth / 8, kHeight / 6, kWidth / 2, kHeight / 6, 0xffffffffu),
            500);
  EXPECT_GT(
      countColour(briefing, kWidth / 8, kHeight / 2, 3 * kWidth / 4, kHeight / 3, kSelectedButton),
      2000);

  // Enter starts; W drives forward
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 1.0; }, 20));
  const Image driving = shot(s, "rcvsim_window_driving.png");
  EXPECT_GT(s.simulation().snapshot().vehicle.chassis.position.x(), 0.3);
  // the zone ahead: a large amber ring and beacon in the main view
  EXPECT_GT(countAmber(driving, 0, kHeight / 4, kWidth, 3 * kHeight / 4), 5000);
  // the middle of the screen is the open view, brighter than under the briefing's panel
  EXPECT_GT(brightness(driving, kWidth / 3, kHeight / 3, kWidth / 3, kHeight / 3),
            brightness(briefing, kWidth / 3, kHeight / 3, kWidth / 3, kHeight / 3) + 10);

  // P pauses: the simulation stands exactly still while frames go on
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  const uint64_t paused_at = s.simulation().stepCount();
  const uint64_t hash = s.simulation().stateHash();
  frames(s, 20);
  EXPECT_EQ(s.simulation().stepCount(), paused_at);
  EXPECT_EQ(s.simulation().stateHash(), hash);
  const Image paused = shot(s, "rcvsim_window_paused.png");
  // "PAUSED" in amber at the top right, under the camera row
  EXPECT_GT(countColour(paused, kWidth / 2, 0, kWidth / 2, kHeight / 2, 0xff28beffu), 20);

  // Down, Enter: restart; the run starts over from its spawn
  tap(SDL_SCANCODE_DOWN);
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.restarts() == 1; }, 10));
  EXPECT_EQ(s.phase(), SessionPhase::Driving);
  EXPECT_LT(s.simulation().time(), 0.5);

  // still holding W: into the zone, to the end screen
  key(SDL_SCANCODE_W, false);
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Ended; }, 90));
  EXPECT_EQ(s.simulation().runState(), RunState::Success);
  key(SDL_SCANCODE_W, false);
  frames(s, 3);
  const uint64_t ended_at = s.simulation().stepCount();
  const Image ended = shot(s, "rcvsim_window_end.png");
  // SUCCESS in the goal's green in the middle; the simulation no longer steps
  EXPECT_GT(
      countColour(ended, kWidth / 4, kHeight / 6, kWidth / 2, kHeight / 2, kObjectiveDoneRgba),
      200);
  frames(s, 5);
  EXPECT_EQ(s.simulation().stepCount(), ended_at);

  // Quit, the last entry, asks once: Back first, then Quit ends the session
  tap(SDL_SCANCODE_UP);
  tap(SDL_SCANCODE_RETURN);
  frames(s, 3);
  EXPECT_EQ(s.phase(), SessionPhase::Ended) << "the first Quit only asks";
  tap(SDL_SCANCODE_DOWN);
  tap(SDL_SCANCODE_RETURN);
  int more = 0;
  while (s.frame() && more < 10) ++more;
  EXPECT_LT(more, 10) << "the session went on after Quit";
}

// A pause in the middle of a window run leaves the state it reaches the same as a run without
// one: the same autopilot for the same simulated time, headless and without frames.
TEST(WindowSession, APausedRunEndsInTheSameStateAsAnUnpausedOne) {
  const fs::path scenario = writeScenario();
  AppOptions options = windowOptions(scenario);
  options.autopilot = "flipflop";
  options.seconds = 2.0;
  options.skip_briefing = true;

  AppOptions plain = options;
  plain.no_render = true;
  auto reference = TrainingSession::create(plain, findAppPaths());
  ASSERT_TRUE(reference.ok()) << reference.describeErrors();
  reference.value()->run();

  auto made = TrainingSession::create(options, findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  ASSERT_EQ(s.phase(), SessionPhase::Driving);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 0.7; }, 20));
  tap(SDL_SCANCODE_P);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Paused; }, 5));
  const uint64_t paused_at = s.simulation().stepCount();
  frames(s, 15);
  EXPECT_EQ(s.simulation().stepCount(), paused_at);
  tap(SDL_SCANCODE_P);  // P again resumes
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  // on to --seconds, where a bounded window run ends by itself
  framesUntil(
      s, [] { return false; }, 60);
  EXPECT_EQ(s.simulation().stepCount(), reference.value()->simulation().stepCount());
  EXPECT_EQ(s.simulation().stateHash(), reference.value()->simulation().stateHash());
  EXPECT_GT(paused_at, 0u);
}

// A window run ended by --seconds leaves on its end screen, panel and result drawn: the shot a
// script takes of it is what the trainee saw. It once quit on the screen's first frame, where
// Dear ImGui had not yet sized the new panel, and the shot showed the dimmed HUD alone.
TEST(WindowSession, ARunEndedBySecondsLeavesItsEndScreenDrawn) {
  AppOptions options = windowOptions(writeScenario());
  options.autopilot = "none";
  options.seconds = 0.5;
  options.skip_briefing = true;
  auto made = TrainingSession::create(options, findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  s.run();
  ASSERT_EQ(s.phase(), SessionPhase::Ended);
  const Image image = shot(s, "bounded_end.png");
  // the panel's title (STOPPED) in red, in the middle third of the screen
  int red = 0;
  for (int y = kHeight / 4; y < kHeight * 3 / 4; ++y)
    for (int x = kWidth / 3; x < kWidth * 2 / 3; ++x) {
      const uint8_t* p = &image.rgba[size_t(y * image.width + x) * 4];
      red += p[0] > 200 && p[1] < 100 && p[2] < 100;
    }
  EXPECT_GT(red, 500) << "no end panel in " << testing::TempDir() << "bounded_end.png";
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

// A recorded run opened for review: it seeks to an event with a key, plays, switches to the free
// camera, and shows each on screen.
TEST(WindowSession, AReviewJumpsToAnEventPlaysAndOrbits) {
  // into a wall, back, and into it again: a run with collisions in it
  const fs::path dir = fs::path(testing::TempDir()) / "rcvsim_review";
  fs::create_directories(dir);
  std::ofstream(dir / "wall.toml") << kGoalAhead << R"(
[[obstacles]]
kind = "block"
x = 4.5
y = 0.0
size = [0.5, 4.0, 1.5]
)";
  std::ofstream(dir / "script.toml") << "[[command]]\nat = 0.0\nthrottle = 1.0\n"
                                        "[[command]]\nat = 3.0\nthrottle = -1.0\n"
                                        "[[command]]\nat = 5.0\nthrottle = 1.0\n";
  AppOptions record;
  record.scenario_path = (dir / "wall.toml").string();
  record.autopilot = "script:" + (dir / "script.toml").string();
  record.seconds = 8.0;
  record.no_render = true;
  record.quiet = true;
  auto recorded = TrainingSession::create(record, findAppPaths());
  ASSERT_TRUE(recorded.ok()) << recorded.describeErrors();
  recorded.value()->run();
  const fs::path file = fs::path(testing::TempDir()) / "rcvsim_review.rec";
  ASSERT_TRUE(writeRecording(file.string(), recorded.value()->recording()).ok());

  AppOptions options;
  options.review = true;
  options.replay_path = file.string();
  options.width = kWidth;
  options.height = kHeight;
  options.mute = true;
  options.quiet = true;
  auto made = ReviewSession::create(options, findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  ReviewSession& s = *made.value();
  const ReviewTrack& track = s.review().track();
  ASSERT_FALSE(track.marks.empty()) << "the run has events";
  EXPECT_NEAR(track.frames.back().time, recorded.value()->simulation().time(), 1e-9);
  frames(s, 3);
  const Image start = shot(s, "rcvsim_review_start.png");
  // the control strip along the bottom says REVIEW in amber
  EXPECT_GT(countAmber(start, kWidth / 5, 6 * kHeight / 10, kWidth / 4, kHeight / 5), 20);

  // ] jumps to the first event: the frame there is another one
  tap(SDL_SCANCODE_RIGHTBRACKET);
  frames(s, 2);
  EXPECT_DOUBLE_EQ(track.cursor, track.marks.front().time);
  const Image at_event = shot(s, "rcvsim_review_event.png");
  EXPECT_NE(start.rgba, at_event.rgba);

  // Space plays on from there, faster with +
  tap(SDL_SCANCODE_EQUALS);
  tap(SDL_SCANCODE_SPACE);
  const double from = track.cursor;
  const Clock::time_point begin = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - begin).count() < 0.5) ASSERT_TRUE(s.frame());
  EXPECT_GT(track.cursor, from + 0.3) << "x2 for half a second";
  EXPECT_TRUE(track.playing || track.cursor == track.frames.back().time);

  // F: the free camera orbits the vehicle, a different view of the same moment
  tap(SDL_SCANCODE_SPACE);
  frames(s, 2);
  const Image own = shot(s, "rcvsim_review_own.png");
  tap(SDL_SCANCODE_F);
  frames(s, 2);
  EXPECT_TRUE(track.free_camera);
  const Image orbit = shot(s, "rcvsim_review_free.png");
  EXPECT_NE(own.rgba, orbit.rgba);

  tap(SDL_SCANCODE_ESCAPE);
  EXPECT_FALSE(s.frame());
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

// the goal-ahead yard over a digital link from a station 20 m behind the spawn
fs::path writeLinkedScenario() {
  const fs::path file = fs::path(testing::TempDir()) / "rcvsim_window_session" / "linked.toml";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << kGoalAhead
                      << "\n[link]\nkind = \"digital\"\nlatency_ms = 100\nstation = [-20.0, 0.0, "
                         "3.0]\n";
  return file;
}

TEST(WindowSession, TheInstructorsPanelOpensAndItsDropoutStopsTheVehicleAndReplays) {
  auto made = TrainingSession::create(windowOptions(writeLinkedScenario()), findAppPaths());
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  TrainingSession& s = *made.value();
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5));
  frames(s, 3);
  const Image before = shot(s, "rcvsim_window_link.png");
  // F2: the panel, the one window with a title bar (ImGui's active title colour)
  tap(SDL_SCANCODE_F2);
  frames(s, 3);
  const Image panel = shot(s, "rcvsim_window_instructor.png");
  constexpr uint32_t kTitle = 0xff7a4a29u;  // (41, 74, 122)
  EXPECT_LT(countColour(before, 0, 0, kWidth, kHeight, kTitle, 6), 50);
  EXPECT_GT(countColour(panel, 0, 0, kWidth, kHeight, kTitle, 6), 1000);

  // W drives; a one-second dropout from the panel stops the vehicle by the failsafe
  key(SDL_SCANCODE_W, true);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 1.5; }, 20));
  LinkFault dropout;
  dropout.kind = LinkFaultKind::Dropout;
  dropout.duration_s = 1.0;
  s.giveCommand(LinkCommand{std::nullopt, dropout});
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().snapshot().link.control_stopped; }, 20));
  // LINK LOST and FAILSAFE STOP blink in red in the status panel, top right: lit in 0.3 s of
  // every 0.5, so within a few frames
  int red = 0;
  for (int i = 0; i < 20 && red <= 30; ++i) {
    frames(s, 1);
    const Image lost = shot(s, "rcvsim_window_link_lost.png");
    red = countColour(lost, kWidth / 2, 0, kWidth / 2, kHeight / 2, kObjectiveFailedRgba, 40);
  }
  EXPECT_GT(red, 30);
  key(SDL_SCANCODE_W, false);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.simulation().time() > 4.0; }, 30));

  // the panel's command is in the recording, and the recording replays to the same state
  const Recording live = s.recording();
  ASSERT_EQ(live.commands.size(), 1u);
  const fs::path rec = fs::path(testing::TempDir()) / "rcvsim_window_session" / "linked.rec";
  ASSERT_TRUE(writeRecording(rec.string(), live).ok());
  AppOptions replay;
  replay.replay_path = rec.string();
  replay.no_render = true;
  replay.quiet = true;
  auto replayed = TrainingSession::create(replay, findAppPaths());
  ASSERT_TRUE(replayed.ok()) << replayed.describeErrors();
  replayed.value()->run();
  EXPECT_EQ(replayed.value()->simulation().stepCount(), live.frame_count);
  EXPECT_EQ(replayed.value()->simulation().stateHash(), live.final_hash);
  bool failsafe = false;
  for (const Event& e : replayed.value()->events()) failsafe |= e.kind() == EventKind::FailsafeStop;
  EXPECT_TRUE(failsafe) << "the replay has the dropout too";
}

}  // namespace
}  // namespace rcvsim
