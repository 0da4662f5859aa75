// The rcvsim executable as CI and an instructor use it: exit codes, replays from anywhere,
// flags a replay refuses, outputs that never go through a link, files checked before a window.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

const std::string kSource = RCVSIM_SOURCE_DIR;

struct AppResult {
  int exit = -1;       ///< the exit status, -1 for a signal
  std::string output;  ///< stdout and stderr together
};

AppResult rcvsim(const std::string& args, const fs::path& cwd = fs::temp_directory_path()) {
  const std::string command =
      "cd '" + cwd.string() +
      "' && env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " RCVSIM_APP " " + args + " 2>&1";
  AppResult run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  run.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_app_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string scenario(const char* name) {
  return kSource + "/scenarios/" + name + ".toml";
}

TEST(AppRun, ExitStatusTellsHowTheRunEnded) {
  // the breach solved
  const AppResult success = rcvsim("--no-render --quiet --scenario " + scenario("breach") +
                                   " --autopilot script:" + kSource +
                                   "/tests/scenario/solutions/breach.toml --seconds 60");
  EXPECT_EQ(success.exit, 0) << success.output;
  // the flip-flop driver touches the marked barrel in the training yard
  const AppResult failure =
      rcvsim("--no-render --quiet --autopilot flipflop --seconds 30 --scenario " +
             scenario("training_yard"));
  EXPECT_EQ(failure.exit, 3) << failure.output;
  EXPECT_NE(failure.output.find("result       failure"), std::string::npos);
  // standing still past the limit
  const fs::path dir = scratch("timeout");
  std::ofstream(dir / "wait.toml")
      << "name = \"wait\"\ntime_limit_s = 10\n[[objectives]]\nkind = \"reach_zone\"\n"
         "zone = { x = 40, y = 0, radius = 2 }\n";
  const AppResult timeout =
      rcvsim("--no-render --quiet --autopilot none --scenario wait.toml", dir);
  EXPECT_EQ(timeout.exit, 4) << timeout.output;
  // stopped by --seconds before anything was settled
  const AppResult stopped =
      rcvsim("--no-render --quiet --autopilot none --seconds 2 --scenario wait.toml", dir);
  EXPECT_EQ(stopped.exit, 5) << stopped.output;
  // bad input is 2, everywhere
  EXPECT_EQ(rcvsim("--seconds -1").exit, 2);
  EXPECT_EQ(rcvsim("--no-render --scenario missing.toml").exit, 2);
  EXPECT_EQ(rcvsim("--check " + scenario("breach") + " missing.toml").exit, 2);
}

TEST(AppRun, ARecordingReplaysFromAnotherFolderAndRefusesWhatItWouldIgnore) {
  // a scenario of the recording's folder, without objectives, so the run lasts the 5 s asked
  const fs::path made = scratch("record"), elsewhere = scratch("replay");
  std::ofstream(made / "open.toml")
      << "name = \"open ground\"\n[[props]]\nname = \"barrel\"\nkind = \"barrel\"\n"
         "x = 6\ny = 0\n";
  const AppResult record = rcvsim(
      "--no-render --quiet --scenario open.toml --autopilot flipflop --seconds 5 --record run.rec",
      made);
  ASSERT_EQ(record.exit, 5) << record.output;
  fs::copy_file(made / "run.rec", elsewhere / "copy.rec");
  const AppResult replay = rcvsim("--no-render --quiet --replay copy.rec", elsewhere);
  EXPECT_EQ(replay.exit, 0) << replay.output;
  EXPECT_NE(replay.output.find("matches the recorded state hash"), std::string::npos);
  for (const char* flag : {"--scenario x.toml", "--seed 3", "--step-hz 120", "--seconds 2"}) {
    const AppResult refused =
        rcvsim(std::string("--no-render --replay copy.rec ") + flag, elsewhere);
    EXPECT_EQ(refused.exit, 2) << flag;
    EXPECT_NE(refused.output.find("cannot be combined with --replay"), std::string::npos);
  }
  // an altered recording is refused before anything is built from it
  std::string text;
  {
    std::ifstream in(elsewhere / "copy.rec");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("seed "), 6, "seed 9");
  std::ofstream(elsewhere / "edited.rec") << text;
  const AppResult edited = rcvsim("--no-render --replay edited.rec", elsewhere);
  EXPECT_EQ(edited.exit, 2);
  EXPECT_NE(edited.output.find("checksum mismatch"), std::string::npos) << edited.output;
}

TEST(AppRun, OutputsReplaceALinkAtTheirNameAndNeverWriteItsTarget) {
  const fs::path dir = scratch("links");
  std::ofstream(dir / "precious.txt") << "keep me";
  for (const char* name : {"out.json", "run.rec", "heard.wav"})
    fs::create_symlink(dir / "precious.txt", dir / name);
  const AppResult run = rcvsim(
      "--no-render --quiet --autopilot none --seconds 1 --json out.json --record run.rec "
      "--audio-wav heard.wav",
      dir);
  EXPECT_EQ(run.exit, 5) << run.output;
  std::ifstream in(dir / "precious.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
  for (const char* name : {"out.json", "run.rec", "heard.wav"}) {
    EXPECT_FALSE(fs::is_symlink(dir / name)) << name;
    EXPECT_GT(fs::file_size(dir / name), 10u) << name;
  }
}

TEST(AppRun, BindingsAreCheckedBeforeAWindowOpensAndByCheck) {
  const fs::path dir = scratch("bindings");
  std::ofstream(dir / "keys.toml") << "[keyboard]\ntow = [\"Escpae\"]\n";
  const AppResult check = rcvsim("--check keys.toml", dir);
  EXPECT_EQ(check.exit, 2);
  EXPECT_NE(check.output.find("keys.toml:2:"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("did you mean `Escape`?"), std::string::npos) << check.output;
  // no display here: the bad file must be what stops the run, before any window is tried
  const AppResult window = rcvsim("--bindings keys.toml --seconds 1", dir);
  EXPECT_EQ(window.exit, 2);
  EXPECT_NE(window.output.find("keys.toml:2:"), std::string::npos) << window.output;
  EXPECT_EQ(window.output.find("SDL"), std::string::npos) << window.output;
  const AppResult good = rcvsim("--check " + kSource + "/assets/input/bindings.toml");
  EXPECT_EQ(good.exit, 0) << good.output;
}

// a window where there is no display would wait on a briefing nobody can see: it fails at once
TEST(AppRun, AWindowWithNoDisplayFailsAtOnceSayingWhy) {
  const auto start = std::chrono::steady_clock::now();
  const AppResult window = rcvsim("--scenario " + scenario("training_yard"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(window.exit, 2) << window.output;
  EXPECT_NE(window.output.find("no display"), std::string::npos) << window.output;
  EXPECT_NE(window.output.find("--headless"), std::string::npos) << window.output;
  EXPECT_LT(seconds, 20.0);
  // the same for a review
  const AppResult review = rcvsim("--review " + kSource + "/scenarios/experts/breach.rec");
  EXPECT_EQ(review.exit, 2) << review.output;
  EXPECT_NE(review.output.find("no display"), std::string::npos) << review.output;
}

// SIGTERM (or SIGINT) ends a run as a quit does: the attempt is stopped, its outputs written
TEST(AppRun, ASignalStopsTheRunAndKeepsItsOutputs) {
  const fs::path dir = scratch("signal");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // a long headless run of the rubble field, standing still: the flip-flop driver breaks its
    // speed limit at 0.3 s and ended the run by itself before the signal came, unless the
    // machine was slow enough to start it after the 3 s
    if (chdir(dir.c_str()) != 0) _exit(99);
    const std::string scenario_file = scenario("rubble_field");
    execl(RCVSIM_APP, RCVSIM_APP, "--headless", "--quiet", "--autopilot", "none", "--seconds",
          "600", "--scenario", scenario_file.c_str(), "--json", "run.json", "--report", "report",
          "--record", "run.rec", static_cast<char*>(nullptr));
    _exit(98);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 5);
  std::ifstream json(dir / "run.json");
  const std::string text(std::istreambuf_iterator<char>(json), {});
  EXPECT_NE(text.find("\"result\": \"stopped\""), std::string::npos) << text.substr(0, 400);
  std::ifstream report(dir / "report" / "report.json");
  const std::string report_text(std::istreambuf_iterator<char>(report), {});
  EXPECT_NE(report_text.find("\"result\": \"stopped\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "report" / "report.html"));
  EXPECT_GT(fs::file_size(dir / "run.rec"), 100u);
  // the recording it left replays to where the run stopped
  const AppResult replay = rcvsim("--replay run.rec --no-render --quiet", dir);
  EXPECT_EQ(replay.exit, 0) << replay.output;
}

}  // namespace
}  // namespace rcvsim
