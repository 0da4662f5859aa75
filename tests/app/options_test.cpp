// The command line of `rcvsim`: every flag read, every bad value reported with the flag's name.
#include <gtest/gtest.h>

#include "options.h"

namespace rcvsim {
namespace {

Result<AppOptions> parse(std::vector<std::string> args) {
  return parseAppOptions(args);
}

// the message the parser gives for `flag`, or empty
std::string errorFor(const Result<AppOptions>& r, const std::string& flag) {
  for (const Error& e : r.errors())
    if (e.field == flag) return e.message;
  return "";
}

TEST(AppOptions, DefaultsAreAWindowOnTheTrainingYard) {
  const Result<AppOptions> r = parse({});
  ASSERT_TRUE(r.ok()) << r.describeErrors();
  EXPECT_FALSE(r->headless);
  EXPECT_FALSE(r->no_render);
  EXPECT_EQ(r->width, 1280);
  EXPECT_EQ(r->height, 720);
  EXPECT_TRUE(r->scenario_path.empty());
  EXPECT_TRUE(r->autopilot.empty());
  EXPECT_FALSE(r->seed.has_value());
  EXPECT_FALSE(r->seconds.has_value()) << "a window runs until the scenario ends";
  EXPECT_FALSE(r->step_hz.has_value()) << "the scenario's own rate";
}

TEST(AppOptions, ReadsEveryFlagAndItsValue) {
  const Result<AppOptions> r = parse({"--headless",   "--size",      "1920x1080",
                                      "--fps",        "60",          "--seconds",
                                      "12.5",         "--autopilot", "script:a.toml",
                                      "--screenshot", "s.png",       "--json",
                                      "r.json",       "--record",    "r.rec",
                                      "--vehicle",    "v.toml",      "--scenario",
                                      "x.toml",       "--seed",      "18446744073709551615",
                                      "--step-hz",    "480",         "--audio-wav",
                                      "a.wav",        "--volume",    "0.5",
                                      "--mute",       "--quiet"});
  ASSERT_TRUE(r.ok()) << r.describeErrors();
  EXPECT_TRUE(r->headless);
  EXPECT_EQ(r->width, 1920);
  EXPECT_EQ(r->height, 1080);
  EXPECT_EQ(r->fps, 60);
  EXPECT_EQ(r->seconds, 12.5);
  EXPECT_EQ(r->autopilot, "script:a.toml");
  EXPECT_EQ(r->screenshot_path, "s.png");
  EXPECT_EQ(r->json_path, "r.json");
  EXPECT_EQ(r->record_path, "r.rec");
  EXPECT_EQ(r->vehicle_path, "v.toml");
  EXPECT_EQ(r->scenario_path, "x.toml");
  EXPECT_EQ(r->seed, 18446744073709551615ull);  // seeds are 64-bit
  EXPECT_EQ(r->step_hz, 480);
  EXPECT_EQ(r->audio_wav_path, "a.wav");
  EXPECT_EQ(r->volume, 0.5);
  EXPECT_TRUE(r->mute);
  EXPECT_TRUE(r->quiet);
}

TEST(AppOptions, BadValuesAreReportedWithTheirFlag) {
  const Result<AppOptions> r =
      parse({"--size", "100x100", "--fps", "0", "--seconds", "-3", "--step-hz", "5", "--seed", "-1",
             "--autopilot", "flipflp", "--volume", "2", "--quality", "ultra", "--bogus"});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(errorFor(r, "--size").find("160x90"), std::string::npos);
  EXPECT_NE(errorFor(r, "--fps").find("[1, 240]"), std::string::npos);
  EXPECT_NE(errorFor(r, "--seconds").find("-3"), std::string::npos);
  EXPECT_NE(errorFor(r, "--step-hz").find("[30, 2000]"), std::string::npos);
  EXPECT_NE(errorFor(r, "--seed").find("non-negative"), std::string::npos);
  EXPECT_NE(errorFor(r, "--autopilot").find("flipflp"), std::string::npos);
  EXPECT_NE(errorFor(r, "--volume").find("[0, 1]"), std::string::npos);
  EXPECT_NE(errorFor(r, "--quality").find("is low, medium or high"), std::string::npos);
  EXPECT_NE(errorFor(r, "--bogus").find("unknown option"), std::string::npos);
}

TEST(AppOptions, QualityAndTheTraineesFlags) {
  const Result<AppOptions> r = parse({"--quality", "medium", "--trainee", "Ana Kovač", "--course",
                                      "c.toml", "--exercise", "gap", "--records", "r.db"});
  ASSERT_TRUE(r.ok()) << r.describeErrors();
  EXPECT_EQ(r->quality, RenderQuality::Medium);
  EXPECT_EQ(r->trainee, "Ana Kovač");
  EXPECT_EQ(r->course_path, "c.toml");
  EXPECT_EQ(r->exercise, "gap");
  EXPECT_EQ(r->records, "r.db");
  EXPECT_EQ(parse({})->quality, RenderQuality::High);
  EXPECT_NE(errorFor(parse({"--exercise", "gap"}), "--exercise").find("needs --course"),
            std::string::npos);
  EXPECT_NE(errorFor(parse({"--trainee", "Ana", "--replay", "x.rec"}), "--trainee")
                .find("a replay or a review is not one"),
            std::string::npos);
}

TEST(AppOptions, TheStationsAddressAndClientsAreReadStrictly) {
  const Result<AppOptions> r = parse({"--station", "0.0.0.0:8740", "--station-clients", "4"});
  ASSERT_TRUE(r.ok()) << r.describeErrors();
  EXPECT_EQ(r->station, "0.0.0.0:8740");
  EXPECT_EQ(r->station_clients, 4);
  EXPECT_EQ(parse({})->station_clients, 8);
  EXPECT_FALSE(parse({})->station.has_value());
  EXPECT_NE(errorFor(parse({"--station", "8740"}), "--station").find("HOST:PORT"),
            std::string::npos);
  EXPECT_NE(errorFor(parse({"--station-clients", "0"}), "--station-clients").find("[1, 64]"),
            std::string::npos);
  EXPECT_NE(errorFor(parse({"--review", "x.rec", "--station", "127.0.0.1:8740"}), "--station")
                .find("a review has its own window"),
            std::string::npos);
}

TEST(AppOptions, AHugeValueOrFlagIsEchoedByItsStartOnly) {
  const std::string huge(100000, '9');
  const Result<AppOptions> r = parse({"--seconds", huge, "--" + huge});
  ASSERT_EQ(r.errors().size(), 2u);
  for (const Error& e : r.errors()) {
    EXPECT_LT(e.describe().size(), 300u) << e.describe().substr(0, 300);
    EXPECT_NE(e.describe().find(" bytes)"), std::string::npos) << e.describe().substr(0, 300);
  }
}

TEST(AppOptions, AFlagWithoutItsValueSaysSo) {
  const Result<AppOptions> r = parse({"--scenario"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(errorFor(r, "--scenario"), "needs a value");
}

TEST(AppOptions, FlagsThatCannotGoTogetherAreRefused) {
  EXPECT_FALSE(errorFor(parse({"--headless", "--no-render"}), "--no-render").empty());
  EXPECT_FALSE(errorFor(parse({"--no-render", "--screenshot", "a.png"}), "--screenshot").empty());
  EXPECT_FALSE(errorFor(parse({"--audio-wav", "a.wav"}), "--audio-wav").empty());
  EXPECT_FALSE(errorFor(parse({"--record", "a", "--replay", "b"}), "--replay").empty());
}

TEST(AppOptions, AReplayRefusesTheFlagsItWouldIgnore) {
  for (const char* flag :
       {"--scenario", "--seed", "--step-hz", "--seconds", "--vehicle", "--autopilot"}) {
    const std::string value = std::string(flag) == "--autopilot" ? "none" : "60";
    const Result<AppOptions> r = parse({"--replay", "run.rec", flag, value});
    ASSERT_FALSE(r.ok()) << flag;
    EXPECT_NE(errorFor(r, flag).find("cannot be combined with --replay"), std::string::npos)
        << flag;
  }
  EXPECT_TRUE(parse({"--replay", "run.rec", "--headless", "--json", "r.json"}).ok());
}

TEST(AppOptions, CheckTakesEveryFileUpToTheNextFlag) {
  const Result<AppOptions> r = parse({"--check", "a.toml", "b.toml", "--quiet"});
  ASSERT_TRUE(r.ok()) << r.describeErrors();
  EXPECT_EQ(r->check_paths, (std::vector<std::string>{"a.toml", "b.toml"}));
  EXPECT_TRUE(r->quiet);
  EXPECT_FALSE(errorFor(parse({"--check"}), "--check").empty());
}

TEST(AppOptions, HelpIsAskedForAndTheUsageNamesEveryFlag) {
  EXPECT_TRUE(parse({"--help"})->help);
  EXPECT_TRUE(parse({"-h"})->help);
  const std::string usage = appUsage();
  for (const char* flag : {"--scenario",   "--headless",  "--no-render", "--seconds", "--size",
                           "--fps",        "--audio-wav", "--volume",    "--mute",    "--autopilot",
                           "--screenshot", "--vehicle",   "--seed",      "--step-hz", "--json",
                           "--record",     "--replay",    "--quiet",     "--check",   "--bindings"})
    EXPECT_NE(usage.find(flag), std::string::npos) << flag;
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

TEST(AppOptions, AReviewReplaysItsRecordingAndItsFramesNeedAHeadlessReview) {
  const Result<AppOptions> review =
      parseAppOptions({"--review", "run.rec", "--headless", "--frames", "out", "--fps", "5"});
  ASSERT_TRUE(review.ok()) << review.describeErrors();
  EXPECT_TRUE(review->review);
  EXPECT_EQ(review->replay_path, "run.rec");
  EXPECT_EQ(review->frames_dir, "out");
  const Result<AppOptions> frames = parseAppOptions({"--frames", "out"});
  EXPECT_NE(errorFor(frames, "--frames").find("--review"), std::string::npos);
  const Result<AppOptions> silent = parseAppOptions({"--review", "run.rec", "--no-render"});
  EXPECT_NE(errorFor(silent, "--review").find("--no-render"), std::string::npos);
  // what a replay cannot honour, a review cannot either
  const Result<AppOptions> other = parseAppOptions({"--review", "run.rec", "--seed", "3"});
  EXPECT_FALSE(errorFor(other, "--seed").empty());
  const Result<AppOptions> report = parseAppOptions({"--report", "dir"});
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report->report_dir, "dir");
}

}  // namespace
}  // namespace rcvsim
