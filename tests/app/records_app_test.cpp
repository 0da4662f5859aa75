// The records as a school uses them, through the rcvsim executable: three headless attempts of
// two trainees on the shipped course give three rows with the scores their report.json files
// have; the course locks an exercise until its prerequisite is passed; `rcvsim records` lists,
// exports CSV, JSON and xAPI statements with the fields a learning record store requires,
// imports an attempt folder once, keeps notes that travel with the report, deletes a trainee;
// the progress page renders in headless Chromium without a script error and shows the
// database's numbers; bad arguments are refused naming the flag.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "../support/app_process.h"
#include "../support/headless_chromium.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::AppRun;

const std::string kSource = RCVSIM_SOURCE_DIR;
const std::string kCourse = kSource + "/courses/mv3_operator.toml";
const std::string kYardExpert = kSource + "/tests/scenario/solutions/training_yard.toml";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class RecordsApp : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchFolder(std::string("records_app_") +
                               testing::UnitTest::GetInstance()->current_test_info()->name());
    db_ = (dir_ / "records.db").string();
  }
  // a headless attempt of `trainee` at the course's next exercise (or `exercise`)
  AppRun attempt(const std::string& trainee, const std::string& autopilot,
                 const std::string& report, const std::string& exercise = "",
                 const std::string& seconds = "60") {
    std::vector<std::string> args = {"--no-render",
                                     "--trainee",
                                     trainee,
                                     "--course",
                                     kCourse,
                                     "--records",
                                     db_,
                                     "--autopilot",
                                     autopilot,
                                     "--seconds",
                                     seconds,
                                     "--report",
                                     (dir_ / report).string()};
    if (!exercise.empty()) args.insert(args.end(), {"--exercise", exercise});
    return test::rcvsim(args, dir_);
  }
  AppRun records(std::vector<std::string> args) {
    args.insert(args.begin(), {"records", "--records", db_});
    return test::rcvsim(args, dir_);
  }
  json exportJson() {
    const AppRun r = records({"export", "--format", "json", "--out", (dir_ / "all.json").string()});
    EXPECT_EQ(r.exit, 0) << r.output;
    return json::parse(readText(dir_ / "all.json"), nullptr, false);
  }
  fs::path dir_;
  std::string db_;
};

TEST_F(RecordsApp, ThreeAttemptsOfTwoTraineesAreThreeRowsWithTheirReportsScores) {
  const AppRun ana = attempt("Ana Kovač", "script:" + kYardExpert, "ana-1");
  EXPECT_EQ(ana.exit, 0) << ana.output;
  EXPECT_NE(ana.output.find("recorded     Ana Kovač, Training yard: success"), std::string::npos)
      << ana.output;
  EXPECT_NE(ana.output.find(", passed"), std::string::npos);
  const AppRun bo1 = attempt("Bo Li", "flipflop", "bo-1", "", "3");
  EXPECT_NE(bo1.output.find("recorded     Bo Li, Training yard:"), std::string::npos) << bo1.output;
  const AppRun bo2 = attempt("Bo Li", "script:" + kYardExpert, "bo-2");
  EXPECT_EQ(bo2.exit, 0) << bo2.output;
  const json all = exportJson();
  ASSERT_TRUE(all.is_object());
  ASSERT_EQ(all["attempts"].size(), 3u);
  ASSERT_EQ(all["trainees"].size(), 2u);
  for (const auto& [folder, index] :
       {std::pair{"ana-1", 0}, std::pair{"bo-1", 1}, std::pair{"bo-2", 2}}) {
    SCOPED_TRACE(folder);
    const json report = json::parse(readText(dir_ / folder / "report.json"));
    const json& row = all["attempts"][size_t(index)];
    EXPECT_EQ(row["id"], report["attempt_id"]);
    EXPECT_EQ(row["trainee"], report["trainee"]["name"]);
    EXPECT_EQ(row["exercise"], "yard");
    EXPECT_EQ(report["trainee"]["course"], "mv3_operator");
    EXPECT_EQ(row["result"], report["result"]);
    EXPECT_DOUBLE_EQ(row["score"].get<double>(), report["score"]["total"].get<double>());
    EXPECT_DOUBLE_EQ(row["skills"]["safety"].get<double>(),
                     report["score"]["skills"]["safety"].get<double>());
    EXPECT_EQ(row["criteria"].size(), report["criteria"].size());
  }
  EXPECT_EQ(all["attempts"][0]["passed"], true);
  EXPECT_EQ(all["attempts"][1]["passed"], false);
  // the list shows each attempt's score as its report has it
  const AppRun list = records({"list"});
  EXPECT_EQ(list.exit, 0) << list.output;
  EXPECT_NE(list.output.find("2 trainees, 3 attempts"), std::string::npos) << list.output;
  char score[32];
  std::snprintf(
      score, sizeof score, "%5.1f",
      json::parse(readText(dir_ / "ana-1" / "report.json"))["score"]["total"].get<double>());
  EXPECT_NE(list.output.find(std::string("success    ") + score + "  passed"), std::string::npos)
      << list.output;
}

TEST_F(RecordsApp, TheCourseLocksAnExerciseUntilItsPrerequisiteIsPassed) {
  // a new trainee: only the yard is open
  const AppRun locked = attempt("Ana", "flipflop", "r1", "hurdle", "2");
  EXPECT_EQ(locked.exit, 2) << locked.output;
  EXPECT_NE(locked.output.find("--exercise: \"hurdle\" is locked: pass yard first"),
            std::string::npos)
      << locked.output;
  // a failed yard leaves it locked, and the next exercise is still the yard
  const AppRun failed = attempt("Ana", "flipflop", "r2", "", "3");
  EXPECT_NE(failed.output.find("exercise     MV-3 operator: Training yard (yard)"),
            std::string::npos)
      << failed.output;
  EXPECT_EQ(attempt("Ana", "flipflop", "r3", "hurdle", "2").exit, 2);
  // passed: the hurdle opens and is the next exercise
  EXPECT_EQ(attempt("Ana", "script:" + kYardExpert, "r4").exit, 0);
  const AppRun next = attempt("Ana", "none", "r5", "", "1");
  EXPECT_NE(next.output.find("exercise     MV-3 operator: Hurdle 10 cm (hurdle)"),
            std::string::npos)
      << next.output;
  const AppRun list = records({"list"});
  EXPECT_NE(list.output.find("yard               passed  2 attempts"), std::string::npos)
      << list.output;
  EXPECT_NE(list.output.find("hurdle             open    1 attempt"), std::string::npos);
  EXPECT_NE(list.output.find("rubble             locked  0 attempts"), std::string::npos);
  // the rubble field wants three lanes: still locked with one of them tried
  EXPECT_EQ(attempt("Ana", "none", "r6", "rubble", "1").exit, 2);
}

TEST_F(RecordsApp, TheXapiExportHasTheFieldsALearningRecordStoreRequires) {
  ASSERT_EQ(attempt("Ana Kovač", "script:" + kYardExpert, "a").exit, 0);
  attempt("Ana Kovač", "none", "b", "hurdle", "1");
  const AppRun exported =
      records({"export", "--format", "xapi", "--out", (dir_ / "xapi.json").string(), "--home-page",
               "https://school.example"});
  ASSERT_EQ(exported.exit, 0) << exported.output;
  const json statements = json::parse(readText(dir_ / "xapi.json"));
  ASSERT_EQ(statements.size(), 2u);
  const std::regex uuid("^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$");
  const std::regex duration("^PT([0-9]+M)?[0-9]+(\\.[0-9]+)?S$");
  const std::regex timestamp("^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\\.[0-9]{3}Z$");
  for (const json& s : statements) {
    EXPECT_TRUE(std::regex_match(s["id"].get<std::string>(), uuid)) << s["id"];
    EXPECT_EQ(s["actor"]["objectType"], "Agent");
    EXPECT_EQ(s["actor"]["account"]["homePage"], "https://school.example");
    EXPECT_EQ(s["actor"]["account"]["name"], "Ana Kovač");
    EXPECT_TRUE(s["verb"]["id"].get<std::string>().starts_with("http://adlnet.gov/expapi/verbs/"));
    EXPECT_EQ(s["object"]["objectType"], "Activity");
    EXPECT_TRUE(s["object"]["id"].get<std::string>().starts_with(
        "https://school.example/courses/mv3_operator/"));
    const double scaled = s["result"]["score"]["scaled"].get<double>();
    EXPECT_GE(scaled, 0.0);
    EXPECT_LE(scaled, 1.0);
    EXPECT_TRUE(s["result"]["success"].is_boolean());
    EXPECT_TRUE(s["result"]["completion"].is_boolean());
    EXPECT_TRUE(std::regex_match(s["result"]["duration"].get<std::string>(), duration))
        << s["result"]["duration"];
    EXPECT_TRUE(s["result"]["extensions"]["https://school.example/xapi/skills"].is_object());
    EXPECT_TRUE(std::regex_match(s["timestamp"].get<std::string>(), timestamp));
    EXPECT_EQ(s["context"]["contextActivities"]["parent"][0]["id"],
              "https://school.example/courses/mv3_operator");
  }
  EXPECT_EQ(statements[0]["verb"]["display"]["en-US"], "passed");
  EXPECT_EQ(statements[0]["result"]["success"], true);
  EXPECT_NEAR(statements[0]["result"]["score"]["scaled"].get<double>(),
              statements[0]["result"]["score"]["raw"].get<double>() / 100, 1e-12);
  EXPECT_EQ(statements[1]["verb"]["display"]["en-US"], "attempted");  // stopped at 1 s
  EXPECT_EQ(statements[1]["result"]["completion"], false);
}

TEST_F(RecordsApp, CsvImportNotesAndDeleteWorkAsAnInstructorUsesThem) {
  // a name a spreadsheet would take for a formula is still a name; its CSV cell is text
  ASSERT_EQ(attempt("=SUM(A1)", "script:" + kYardExpert, "a").exit, 0);
  ASSERT_EQ(records({"export", "--format", "csv", "--out", (dir_ / "a.csv").string()}).exit, 0);
  const std::string csv = readText(dir_ / "a.csv");
  EXPECT_TRUE(csv.starts_with("id,trainee,course,exercise,")) << csv;
  EXPECT_NE(csv.find(",\"'=SUM(A1)\",\"mv3_operator\",\"yard\","), std::string::npos) << csv;
  // another station's attempt, made while it kept its own records, comes in once
  const std::string elsewhere = (dir_ / "station2.db").string();
  const AppRun other =
      test::rcvsim({"--no-render", "--trainee", "Bo Li", "--records", elsewhere, "--autopilot",
                    "none", "--seconds", "1", "--report", (dir_ / "station2").string()},
                   dir_);
  ASSERT_EQ(other.exit, 5) << other.output;
  const AppRun imported = records({"import", (dir_ / "station2").string()});
  EXPECT_EQ(imported.exit, 0) << imported.output;
  EXPECT_NE(imported.output.find("imported"), std::string::npos) << imported.output;
  EXPECT_NE(records({"import", (dir_ / "station2").string()}).output.find("had"),
            std::string::npos);
  json all = exportJson();
  ASSERT_EQ(all["attempts"].size(), 2u);
  const json report = json::parse(readText(dir_ / "station2" / "report.json"));
  EXPECT_EQ(all["attempts"][1]["id"], report["attempt_id"]);
  EXPECT_EQ(all["attempts"][1]["trainee"], "Bo Li");
  EXPECT_EQ(all["attempts"][1]["result"], "stopped");
  // a folder that is no attempt's is refused naming its file
  fs::create_directories(dir_ / "empty");
  const AppRun refused = records({"import", (dir_ / "empty").string()});
  EXPECT_EQ(refused.exit, 2);
  EXPECT_NE(refused.output.find("empty/report.json"), std::string::npos) << refused.output;
  // notes by the id's start, as list prints it; they go with the attempt's report
  const std::string id = all["attempts"][0]["id"];
  const AppRun noted =
      records({"notes", id.substr(0, 8), "Stopped short of the line; good mirrors."});
  EXPECT_EQ(noted.exit, 0) << noted.output;
  all = exportJson();
  EXPECT_EQ(all["attempts"][0]["notes"], "Stopped short of the line; good mirrors.");
  ASSERT_EQ(records({"report", "--out", (dir_ / "progress").string()}).exit, 0);
  const json kept = json::parse(readText(dir_ / "progress" / "attempts" / id / "report.json"));
  EXPECT_EQ(kept["notes"], "Stopped short of the line; good mirrors.");
  const std::string page = readText(dir_ / "progress" / "attempts" / id / "report.html");
  EXPECT_NE(page.find("\"progress_page\":\"../../index.html#trainee=%3DSUM%28A1%29\""),
            std::string::npos);
  // deleting a trainee takes theirs only
  const AppRun deleted = records({"delete", "--trainee", "Bo Li"});
  EXPECT_EQ(deleted.exit, 0) << deleted.output;
  EXPECT_NE(deleted.output.find("deleted      Bo Li and 1 attempt of theirs"), std::string::npos);
  all = exportJson();
  ASSERT_EQ(all["attempts"].size(), 1u);
  EXPECT_EQ(all["trainees"].size(), 1u);
  EXPECT_EQ(records({"delete", "--trainee", "Nobody"}).exit, 2);
}

TEST_F(RecordsApp, BadArgumentsAreRefusedNamingTheFlag) {
  for (const auto& [args, expected] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{}, "says what to do"},
           {{"lsit"}, "unknown command \"lsit\""},
           {{"export", "--format", "xml", "--out", "x"}, "--format: is csv, json or xapi"},
           {{"export", "--format", "csv"}, "--out: names where to write"},
           {{"delete"}, "--trainee: names whom to delete"},
           {{"notes", "abc"}, "notes: takes 2 operand(s), not 1"},
           {{"list", "--frobnicate"}, "--frobnicate: unknown flag"},
           {{"notes", "0000", "text"}, "no attempt has the id \"0000\""}}) {
    const AppRun r = records(args);
    EXPECT_EQ(r.exit, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  }
  // the run's own flags
  const AppRun no_trainee = test::rcvsim({"--no-render", "--course", kCourse}, dir_);
  EXPECT_EQ(no_trainee.exit, 2);
  EXPECT_NE(no_trainee.output.find("--course: needs --trainee"), std::string::npos);
  const AppRun bad_name = test::rcvsim({"--no-render", "--trainee", " Ana"}, dir_);
  EXPECT_EQ(bad_name.exit, 2);
  EXPECT_NE(bad_name.output.find("--trainee: a trainee's name has no spaces at its ends"),
            std::string::npos)
      << bad_name.output;
  const AppRun bad_records = test::rcvsim(
      {"--no-render", "--trainee", "Ana", "--records", dir_.string(), "--seconds", "1"}, dir_);
  EXPECT_EQ(bad_records.exit, 2) << bad_records.output;
  EXPECT_NE(bad_records.output.find(dir_.string()), std::string::npos) << bad_records.output;
}

TEST_F(RecordsApp, TheProgressPageRendersInChromiumWithTheDatabasesNumbers) {
  ASSERT_TRUE(fs::exists(test::kChromium)) << "run tools/setup, which installs chromium";
  ASSERT_EQ(attempt("Ana Kovač", "script:" + kYardExpert, "a1").exit, 0);
  attempt("Ana Kovač", "none", "a2", "hurdle", "1");
  attempt("Bo Li", "flipflop", "b1", "", "3");
  const AppRun written = records({"report", "--out", (dir_ / "progress").string()});
  ASSERT_EQ(written.exit, 0) << written.output;
  const fs::path page = dir_ / "progress" / "index.html";
  const std::string dom = test::chromium(dir_, "--dump-dom", page);
  const auto status = test::pageStatus(dom);
  ASSERT_TRUE(status.count("errors")) << readText(dir_ / "chromium.log");
  EXPECT_EQ(status.at("errors"), "0") << status.at("text");
  EXPECT_EQ(status.at("trainees"), "2");
  EXPECT_EQ(status.at("attempts"), "3");
  EXPECT_EQ(status.at("canvases"), "2");
  EXPECT_EQ(status.at("nonblank"), "2");
  // every cell of the class matrix as the database has it: best score, attempts, passed, state
  const json all = exportJson();
  const std::regex cell(
      "<td class=\"cell [a-z]+\" data-trainee=\"([^\"]+)\" data-course=\"mv3_operator\" "
      "data-exercise=\"([a-z_]+)\" data-state=\"([a-z]+)\" data-best=\"([0-9.]*)\" "
      "data-attempts=\"([0-9]+)\" data-passed=\"([01])\"");
  int cells = 0, tried = 0;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), cell); it != std::sregex_iterator();
       ++it) {
    const std::string trainee = (*it)[1], exercise = (*it)[2];
    ++cells;
    double best = -1;
    int attempts = 0;
    bool passed = false;
    for (const json& a : all["attempts"])
      if (a["trainee"] == trainee && a["exercise"] == exercise) {
        ++attempts;
        best = std::max(best, a["score"].get<double>());
        passed |= a["passed"].get<bool>();
      }
    SCOPED_TRACE(trainee + " " + exercise);
    EXPECT_EQ(std::stoi((*it)[5]), attempts);
    EXPECT_EQ((*it)[6] == "1", passed);
    if (attempts) {
      ++tried;
      char text[32];
      std::snprintf(text, sizeof text, "%.1f", best);
      EXPECT_EQ((*it)[4], text);
    }
    if (trainee == "Bo Li" && exercise == "hurdle") {
      EXPECT_EQ((*it)[3], "locked");
    }
    if (trainee == "Ana Kovač" && exercise == "gap") {
      EXPECT_EQ((*it)[3], "open");
    }
  }
  EXPECT_EQ(cells, 2 * 11);
  EXPECT_EQ(tried, 3);  // Ana's yard and hurdle, Bo's yard
  // one trainee's page by its address, as a run report links to it
  const std::string bo_dom = test::chromium(dir_, "--dump-dom", page, "#trainee=Bo%20Li");
  const auto bo_status = test::pageStatus(bo_dom);
  ASSERT_TRUE(bo_status.count("shown")) << readText(dir_ / "chromium.log");
  EXPECT_EQ(bo_status.at("shown"), "Bo Li");
  EXPECT_EQ(bo_status.at("errors"), "0");
}

}  // namespace
}  // namespace rcvsim
