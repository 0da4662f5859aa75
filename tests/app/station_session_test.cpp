// A run with an instructor's station, as instructors use it: commands sent to a headless run's
// station go into its recording and its report with the instructor as source and replay to the
// same hash; a pause holds the run; fifty clients and one that never reads leave the run's
// state hash as it is without them; the page in headless Chromium shows the live run, and a
// click on its dropout button stops the vehicle by the failsafe.
#include <gtest/gtest.h>

// the project's headers before httplib.h, whose OpenSSL headers define names Eigen uses
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"
#include "training_session.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "../support/headless_chromium.h"
#include "../support/simulation_fixture.h"
#include "../support/station_client.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::string kLinked = RCVSIM_SOURCE_DIR "/scenarios/long_approach.toml";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_station_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// a session run on its own thread (its GL context is made, used and let go there); the
// station's port is known once it is built, and `after` sees the session once it has finished
class SessionThread {
 public:
  using After = std::function<void(TrainingSession&)>;
  SessionThread(std::vector<std::string> args, After after) {
    thread_ = std::thread([this, args, after] {
      Result<AppOptions> options = parseAppOptions(args);
      if (!options) {
        error_ = options.describeErrors();
        port_.set_value(-1);
        return;
      }
      const AppPaths paths = findAppPaths();
      Result<std::unique_ptr<TrainingSession>> made =
          TrainingSession::create(options.value(), paths);
      if (!made) {
        error_ = made.describeErrors();
        port_.set_value(-1);
        return;
      }
      session_ = std::move(made).value();
      port_.set_value(session_->station() ? session_->station()->server().port() : 0);
      session_->run();
      exit_ = session_->finish(paths);
      after(*session_);
      session_.reset();
    });
  }
  ~SessionThread() { join(); }
  int port() { return port_future_.get(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  const std::string& error() const { return error_; }
  int exitCode() const { return exit_; }

 private:
  std::promise<int> port_;
  std::shared_future<int> port_future_ = port_.get_future().share();
  std::unique_ptr<TrainingSession> session_;
  std::string error_;
  int exit_ = -1;
  std::thread thread_;
};

httplib::Client client(int port) {
  return test::stationClient(port);
}

double stateTime(httplib::Client& c) {
  auto r = c.Get("/api/state");
  if (!r || r->status != 200) return -1;
  const Json state = Json::parse(r->body, nullptr, false);
  return state.is_object() ? state.value("time_s", -1.0) : -1;
}

void waitForTime(httplib::Client& c, double t) {
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (stateTime(c) < t && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

int post(httplib::Client& c, const std::string& json) {
  auto r = c.Post("/api/command", json, "application/json");
  return r ? r->status : -1;
}

// the recording replayed through a fresh simulation of its scenario: the hash it ends on
uint64_t replayedHash(const Recording& recording, const Scenario& scenario) {
  Recording here = recording;
  here.scenario_folder = ".";  // as a recording written beside its scenario says it
  const std::string text = formatRecording(here);
  Result<Recording> parsed = parseRecording(text, "station.rec");
  EXPECT_TRUE(parsed.ok()) << parsed.describeErrors() << "\n"
                           << text.substr(text.rfind("# the instructor"));
  if (!parsed) return 0;
  std::unique_ptr<Simulation> sim = test::buildSimulation(scenario);
  return sim ? test::replayThrough(*sim, parsed.value()) : 0;
}

TEST(StationSession, CommandsGoIntoTheRecordingAndTheReportAsTheInstructorsAndReplayAlike) {
  const fs::path dir = scratch("commands");
  Recording recording;
  std::vector<Event> events;
  uint64_t replayed = 0;
  SessionThread run({"--no-render", "--scenario", kLinked, "--seconds", "5", "--quiet", "--station",
                     "127.0.0.1:0", "--report", (dir / "report").string()},
                    [&](TrainingSession& s) {
                      recording = s.recording();
                      events = s.events();
                      replayed = replayedHash(recording, s.scenario());
                    });
  const int port = run.port();
  ASSERT_GT(port, 0) << run.error();
  httplib::Client c = client(port);
  waitForTime(c, 0.8);
  EXPECT_EQ(post(c, R"({"command":"fault","kind":"dropout","duration_s":1})"), 202);
  EXPECT_EQ(post(c, R"({"command":"vehicle_fault","kind":"power","fraction":0.5,"duration_s":2})"),
            202);
  EXPECT_EQ(post(c, R"({"command":"weather","fog_density":0.04,"time_of_day_h":17})"), 202);
  EXPECT_EQ(post(c, R"({"command":"message","text":"Keep left of the trees"})"), 202);
  EXPECT_EQ(post(c, R"({"command":"note","text":"Hesitant at the start"})"), 202);
  EXPECT_EQ(post(c, R"({"command":"note","text":"Good recovery"})"), 202);
  EXPECT_EQ(post(c, R"({"command":"fault","kind":"dropout","duration_s":"long"})"), 400);
  waitForTime(c, 1.5);
  // a pause holds the run where it is, whatever the wall clock does
  EXPECT_EQ(post(c, R"({"command":"pause"})"), 202);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double paused_at = stateTime(c);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_EQ(stateTime(c), paused_at) << "the run went on while paused";
  EXPECT_EQ(post(c, R"({"command":"resume"})"), 202);
  run.join();
  ASSERT_TRUE(run.error().empty()) << run.error();

  EXPECT_EQ(recording.commands.size(), 8u);
  std::map<std::string, int> instructors;
  for (const Event& e : events)
    if (e.source == EventSource::Instructor) ++instructors[eventKindName(e.kind())];
  EXPECT_EQ(instructors["link_fault"], 1);
  EXPECT_EQ(instructors["vehicle_fault"], 1);
  EXPECT_EQ(instructors["weather_changed"], 1);
  EXPECT_EQ(instructors["instructor_message"], 1);
  EXPECT_EQ(instructors["instructor_note"], 2);
  EXPECT_EQ(instructors["instructor_order"], 2) << "the pause and the resume";
  EXPECT_EQ(replayed, recording.final_hash);

  // the report lists them with the instructor as source, and its recording replays them
  std::ifstream in(dir / "report" / "report.json");
  const Json report = Json::parse(in, nullptr, false);
  ASSERT_TRUE(report.is_object());
  std::vector<std::string> notes;
  for (const Json& e : report["events"])
    if (e["kind"] == "instructor_note") {
      EXPECT_EQ(e["source"], "instructor");
      notes.push_back(e["text"]);
    }
  EXPECT_EQ(notes,
            (std::vector<std::string>{"note: Hesitant at the start", "note: Good recovery"}));
  Result<Recording> kept = readRecording((dir / "report" / "run.rec").string());
  ASSERT_TRUE(kept.ok()) << kept.describeErrors();
  EXPECT_EQ(kept->commands.size(), 8u);
}

TEST(StationSession, FiftyClientsAndOneThatNeverReadsLeaveTheRunAsWithoutThem) {
  const std::vector<std::string> base = {"--headless", "--scenario", kLinked,  "--seconds",
                                         "4",          "--quiet",    "--size", "640x360"};
  std::vector<std::string> watched = base;
  watched.insert(watched.end(), {"--station", "127.0.0.1:0"});
  uint64_t watched_hash = 0, watched_steps = 0, commands = 99;
  SessionThread run(watched, [&](TrainingSession& s) {
    watched_hash = s.simulation().stateHash();
    watched_steps = s.simulation().stepCount();
    commands = s.station()->server().counts().commands;
  });
  const int port = run.port();
  ASSERT_GT(port, 0) << run.error();
  const int silent = test::openSilentStream(port);
  ASSERT_GE(silent, 0);
  std::atomic<bool> done = false;
  std::atomic<int> answers = 0;
  std::vector<std::thread> clients;
  for (int i = 0; i < 50; ++i)
    clients.emplace_back([&, i] {
      httplib::Client c = client(port);
      const char* paths[] = {"/api/state", "/api/feed/main.jpg", "/api/map", "/",
                             "/api/feed/front.jpg"};
      for (int k = 0; !done; ++k)
        if (auto r = c.Get(paths[(i + k) % 5])) ++answers;
    });
  run.join();
  done = true;
  for (std::thread& t : clients) t.join();
  close(silent);
  ASSERT_TRUE(run.error().empty()) << run.error();
  EXPECT_GT(answers, 500) << "the clients were served all along";
  EXPECT_EQ(commands, 0u);

  uint64_t alone_hash = 1, alone_steps = 0;
  SessionThread alone(base, [&](TrainingSession& s) {
    alone_hash = s.simulation().stateHash();
    alone_steps = s.simulation().stepCount();
  });
  ASSERT_EQ(alone.port(), 0) << alone.error();
  alone.join();
  EXPECT_EQ(watched_hash, alone_hash);
  EXPECT_EQ(watched_steps, alone_steps);
}

TEST(StationSession, ThePageShowsTheLiveRunAndItsDropoutButtonStopsTheVehicleByTheFailsafe) {
  const fs::path dir = scratch("page");
  std::vector<Event> events;
  std::string result;
  SessionThread run({"--headless", "--scenario", kLinked, "--seconds", "40", "--quiet", "--size",
                     "960x540", "--station", "127.0.0.1:0"},
                    [&](TrainingSession& s) {
                      events = s.events();
                      result = s.attempt().resultName();
                    });
  const int port = run.port();
  ASSERT_GT(port, 0) << run.error();
  httplib::Client c = client(port);
  waitForTime(c, 1.0);
  // the page follows the state by polling (#poll), as a headless browser's virtual clock stands
  // still while a stream is open, and clicks its own dropout button once it has a state
  const std::string dom =
      test::chromiumDom("http://127.0.0.1:" + std::to_string(port) + "/#poll&click=dropout",
                        (dir / "profile").string(), 8000);
  EXPECT_EQ(post(c, R"({"command":"end"})"), 202);
  run.join();
  ASSERT_TRUE(run.error().empty()) << run.error();

  std::map<std::string, std::string> status = test::pageStatus(dom);
  EXPECT_EQ(status["errors"], "0") << dom.substr(0, 2000);
  EXPECT_GE(std::stoi(status["states"].empty() ? "0" : status["states"]), 5);
  EXPECT_GT(std::stod(status["time"].empty() ? "0" : status["time"]), 1.0);
  EXPECT_EQ(status["objectives"], "2");
  EXPECT_EQ(status["map"], "drawn");
  EXPECT_EQ(status["feed"], "640") << "the trainee's view arrived, at the station's width";
  EXPECT_EQ(status["accepted"], "1");
  EXPECT_EQ(status["failsafe"], "true");
  // the dropout was the instructor's, and the failsafe stopped the vehicle after it
  double dropout_at = -1, stopped_at = -1;
  for (const Event& e : events) {
    if (e.kind() == EventKind::LinkFaultStarted && e.source == EventSource::Instructor)
      dropout_at = e.time;
    if (e.kind() == EventKind::FailsafeStop && dropout_at >= 0 && stopped_at < 0)
      stopped_at = e.time;
  }
  ASSERT_GE(dropout_at, 0);
  EXPECT_GT(stopped_at, dropout_at);
  EXPECT_LT(stopped_at - dropout_at, 1.5) << "within the control timeout and a link update";
  EXPECT_EQ(result, "stopped");
}

}  // namespace
}  // namespace rcvsim
