// report.html as an instructor's browser shows it: writeReportPage's page is self-contained and
// keeps its data inside its <script>; headless chromium draws it from a file:// URL without an
// error (the page reports what it drew in #rcvsim-status), for a full run and for an empty one;
// its screenshot shows the map and the result's colour; a planted error is seen; and a missing
// template or Chart.js is an error that names the file.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "../support/headless_chromium.h"
#include "rcvsim/render/image.h"
#include "report_page.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kChartJs = RCVSIM_CHART_JS;
const std::string kTemplate = RCVSIM_REPORT_TEMPLATE;
const std::string kHostile = "</script><b>bold";  // would end the data's <script> if not escaped

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_report_page_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

json square(double x, double y, double half) {
  return json::array(
      {{x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}});
}

// a drive of 300 samples (30 s) that weaves and turns, speeding up and slowing down
json sampleSeries() {
  json s = {{"dt_s", 0.1}};
  double x = -12.0, y = -9.0, heading = 0.2;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.1 * i;
    const double speed = 0.15 + 1.3 * std::pow(std::sin(M_PI * t / 30.0), 2);
    heading += 0.1 * (0.09 + 0.12 * std::cos(t / 2.5));
    x += 0.1 * speed * std::cos(heading);
    y += 0.1 * speed * std::sin(heading);
    s["t"].push_back(t);
    s["x"].push_back(x);
    s["y"].push_back(y);
    s["speed_mps"].push_back(speed);
    s["throttle"].push_back(std::cos(M_PI * t / 30.0));
    s["steering"].push_back(0.6 * std::cos(t / 2.5));
    s["roll_deg"].push_back(3.0 * std::sin(t / 2.0));
    s["pitch_deg"].push_back(2.0 * std::cos(t / 3.0));
    s["camera"].push_back(t < 9.0 ? 2 : t < 14.0 ? 0 : t < 27.0 ? 2 : 5);
  }
  return s;
}

json sampleExpert(const json& series) {
  json expert = {{"file", "experts/training_yard.rec"}, {"time_s", 26.0}};
  for (size_t i = 0; i < series["x"].size(); i += 3) {
    expert["x"].push_back(series["x"][i].get<double>() + 0.8 * std::sin(0.05 * double(i)));
    expert["y"].push_back(series["y"][i].get<double>() - 0.6);
  }
  return expert;
}

// a prop as report.json writes it: its footprint where it started and where it ended
json prop(const std::string& name, const json& start, const json& end, const json& size,
          const char* state) {
  const auto pose = [](const json& p) {
    return p.is_null() ? json(nullptr) : json{{"x", p[0]}, {"y", p[1]}, {"yaw_deg", p[2]}};
  };
  return {
      {"name", name}, {"size", size}, {"start", pose(start)}, {"end", pose(end)}, {"state", state}};
}

json sampleMap() {
  json zones = json::array();
  zones.push_back(
      {{"outline", square(-8, 6, 2.5)}, {"state", "done"}, {"no_go", false}, {"lane", false}});
  zones.push_back(
      {{"outline", square(2, 12, 2)}, {"state", "current"}, {"no_go", false}, {"lane", false}});
  zones.push_back(
      {{"outline", square(8, 2, 2)}, {"state", "pending"}, {"no_go", false}, {"lane", false}});
  zones.push_back(
      {{"outline", square(-4, -2, 1.5)}, {"state", "failed"}, {"no_go", false}, {"lane", false}});
  zones.push_back(
      {{"outline", square(4, -6, 2.5)}, {"state", "pending"}, {"no_go", true}, {"lane", false}});
  zones.push_back({{"outline", json::array({{-12, -11}, {0, -11}, {0, -7}, {-12, -7}})},
                   {"state", "done"},
                   {"no_go", false},
                   {"lane", true}});
  return {{"bounds", {-64, -64, 64, 64}},
          {"zones", zones},
          {"props",
           {prop("barrel_marked", {3.0, 4.0, 0.0}, {3.0, 4.0, 0.0}, {0.6, 0.6}, "whole"),
            // pushed 2 m and turned: drawn where it ended, outlined where it started
            prop("crate_2", {-2.0, 8.5, 20.0}, {-0.5, 7.0, 65.0}, {1.0, 1.0}, "whole"),
            // a wall broken through: its outline alone
            prop("wall_east", {-8.0, 0.0, 90.0}, json(nullptr), {3.0, 0.1}, "broken"),
            prop(kHostile, {6.0, 9.0, 0.0}, {6.0, 9.0, 0.0}, {0.8, 0.8}, "whole")}},
          {"obstacles",
           {{{"name", ""}, {"x", 10.0}, {"y", 8.0}, {"size", {3.0, 1.0}}, {"yaw_deg", 30}},
            {{"name", "wall"}, {"x", -14.0}, {"y", 4.0}, {"size", {0.5, 8.0}}, {"yaw_deg", 0}}}}};
}

json sampleEvents(const json& series) {
  const auto at = [&](int i) { return json{series["x"][i], series["y"][i]}; };
  const auto event = [&](int i, const char* kind, const std::string& text) {
    return json{
        {"t", series["t"][i]}, {"kind", kind}, {"text", text}, {"x", at(i)[0]}, {"y", at(i)[1]}};
  };
  json events = json::array({event(62, "impact", "hull hit crate `crate_2`"),
                             event(95, "break", "the spike broke " + kHostile),
                             event(140, "impact", "guard hit the wall"),
                             event(181, "vehicle_reset", "back to the last safe pose"),
                             event(299, "objective_done", "Park in the green zone\u2028now")});
  events.push_back({{"t", 40.0 / 3},
                    {"kind", "gear_changed"},
                    {"text", "gear 2"},
                    {"x", nullptr},
                    {"y", nullptr}});
  return events;
}

json criterion(const char* metric, const char* skill, double weight, bool higher, double success,
               double acceptable, double actual, double score, const std::string& why) {
  return {{"metric", metric},           {"skill", skill},     {"weight", weight},
          {"higher_is_better", higher}, {"success", success}, {"acceptable", acceptable},
          {"actual", actual},           {"score", score},     {"band", nullptr},
          {"deduction", nullptr},       {"abort", nullptr},   {"why", why}};
}

json sampleReport() {
  const json series = sampleSeries();
  json criteria = json::array(
      {criterion("impacts", "safety", 2, false, 0, 2, 2, 50, "2 impacts (success 0, acceptable 2)"),
       criterion("max_tilt_deg", "safety", 1, false, 15, 25, 12, 100, "tilt 12° " + kHostile),
       criterion("time_s", "time", 1, false, 30, 60, 29.9, 100, "29.9 s"),
       criterion("camera_switches", "camera", 1, true, 2, 1, 3, 100, "3 switches")});
  criteria[1]["abort"] = 40;
  criteria[2]["band"] = {20, 30};
  criteria[0]["deduction"] = 25;
  return {{"schema", "rcvsim-report"},
          {"version", 1},
          {"scenario",
           {{"name", "Training yard"},
            {"file", "training_yard.toml"},
            {"seed", 1},
            {"step_hz", 240},
            {"vehicle", "MV-3"},
            {"time_limit_s", 900},
            {"conditions",
             {{"dust", true},
              {"dust_density", 1.0},
              {"fog_density", 0.0},
              {"time_of_day_h", 10.5},
              {"wind_mps", 0.43}}}}},
          {"result", "success"},
          {"abort", ""},
          {"score",
           {{"total", 83.5},
            {"skills", {{"safety", 66.7}, {"precision", 75.0}, {"time", 100.0}, {"camera", 100.0}}},
            {"lines",
             {"impacts 2: success <= 0, acceptable <= 2: 50 of 100 (weight 2)",
              "time_s 29.9: success <= 30, acceptable <= 60: 100 of 100 (weight 1)"}}}},
          {"criteria", criteria},
          {"metrics",
           {{"time_s", 29.9},
            {"distance_m", 31.2},
            {"max_speed_mps", 1.45},
            {"impacts", 2},
            {"impacts_by_severity", {{"light", 1}, {"moderate", 1}, {"severe", 0}}},
            {"impacts_by_target", {{"crate_2", 1}, {"wall", 1}}},
            {"max_tilt_deg", 12.0},
            {"camera_time_s", {{"front", 23.1}, {"rear left", 5.0}}},
            {"objectives_met_pct", 100.0}}},
          {"objectives",
           {{{"description", "Park in the green zone by the north wall."},
             {"kind", "reach_zone"},
             {"state", "done"},
             {"settled_s", 29.9},
             {"optional", false}},
            {{"description", "Stay out of the red zone."},
             {"kind", "avoid_zone"},
             {"state", "pending"},
             {"settled_s", nullptr},
             {"optional", true}}}},
          {"map", sampleMap()},
          {"series", series},
          {"cameras",
           {"rear left", "front left", "front", "front right", "rear right", "third person"}},
          {"expert", sampleExpert(series)},
          {"events", sampleEvents(series)}};
}

// no series, expert, events or zones, and a score that was never computed
json minimalReport() {
  return {{"schema", "rcvsim-report"},
          {"version", 1},
          {"scenario", {{"name", "Empty"}, {"conditions", nullptr}}},
          {"result", "stopped"},
          {"score",
           {{"total", nullptr},
            {"skills", {{"safety", nullptr}, {"time", nullptr}}},
            {"lines", json::array()}}},
          {"criteria", json::array()},
          {"metrics", json::object()},
          {"objectives", json::array()},
          {"map", {{"bounds", {-64, -64, 64, 64}}, {"zones", json::array()}}},
          {"series", {{"dt_s", 0.1}, {"t", json::array()}}},
          {"cameras", json::array()},
          {"expert", nullptr},
          {"events", json::array()}};
}

fs::path writePage(const fs::path& dir, const json& report) {
  const fs::path page = dir / "report.html";
  const Status written = writeReportPage(page.string(), report, kTemplate, kChartJs);
  EXPECT_TRUE(written.ok()) << written.describeErrors();
  return page;
}

int count(const std::map<std::string, std::string>& status, const std::string& key) {
  const auto found = status.find(key);
  return found == status.end() || found->second.empty() ? -1 : std::stoi(found->second);
}

std::map<std::string, std::string> drawnStatus(const fs::path& dir, const fs::path& page) {
  const std::string dom = test::chromium(dir, "--dump-dom", page);
  const auto status = test::pageStatus(dom);
  EXPECT_TRUE(status.count("errors")) << "the page wrote no status; chromium said:\n"
                                      << readText(dir / "chromium.log") << "\nDOM tail:\n"
                                      << dom.substr(dom.size() > 2000 ? dom.size() - 2000 : 0);
  return status;
}

#define REQUIRE_CHROMIUM()                 \
  ASSERT_TRUE(fs::exists(test::kChromium)) \
      << test::kChromium << " is missing: run tools/setup, which installs chromium"

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
};

Rect rectOf(const std::string& text) {
  Rect r;
  std::sscanf(text.c_str(), "%d,%d,%d,%d", &r.x, &r.y, &r.width, &r.height);
  return r;
}

// colours quantised to 4 bits a channel, so antialiasing alone does not make a region busy
size_t coloursIn(const Image& image) {
  std::set<int> colours;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      colours.insert((p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4));
    }
  return colours.size();
}

// pixels near `rgb`, each channel within `tolerance`
int pixelsNear(const Image& image, int r, int g, int b, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      n += std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
           std::abs(p[2] - b) <= tolerance;
    }
  return n;
}

TEST(ReportPage, SampleIsSelfContainedAndKeepsItsDataInsideItsScript) {
  const fs::path dir = scratch("contained");
  const json report = sampleReport();
  const std::string page = readText(writePage(dir, report));
  const std::string chart_js = readText(kChartJs);
  ASSERT_FALSE(chart_js.empty());
  // Chart.js is inlined as it is; its licence comments name its home pages, nothing else may
  const size_t library = page.find(chart_js);
  ASSERT_NE(library, std::string::npos) << "Chart.js is not inlined verbatim";
  const std::string own = page.substr(0, library) + page.substr(library + chart_js.size());
  EXPECT_EQ(own.find("http://"), std::string::npos);
  EXPECT_EQ(own.find("https://"), std::string::npos);
  std::string lower = own;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* reference : {"src=", "href=", "<link", "@import", "url("})
    EXPECT_EQ(lower.find(reference), std::string::npos) << reference;
  EXPECT_EQ(chart_js.find("src="), std::string::npos);
  EXPECT_EQ(page.find("RCVSIM_CHART_JS"), std::string::npos);
  // the data block runs to its own </script>: it parses back to the report, hostile text too
  const std::string start = "const REPORT = ";
  const size_t data = page.find(start);
  ASSERT_NE(data, std::string::npos);
  const size_t end = page.find("</script>", data);
  ASSERT_NE(end, std::string::npos);
  std::string block = page.substr(data + start.size(), end - data - start.size());
  ASSERT_TRUE(block.ends_with(";")) << block.substr(block.size() - 40);
  block.pop_back();
  EXPECT_EQ(block.find('<'), std::string::npos);
  EXPECT_EQ(block.find("\xe2\x80\xa8"), std::string::npos) << "U+2028 is left raw";
  EXPECT_NE(block.find("\\u003c/script\\u003e\\u003cb\\u003e"), std::string::npos);
  EXPECT_EQ(json::parse(block, nullptr, false), report);
}

TEST(ReportPage, SampleDrawsEveryCanvasWithoutAnErrorAndItsScreenshotShowsMapAndResult) {
  REQUIRE_CHROMIUM();
  const fs::path dir = scratch("sample");
  const fs::path page = writePage(dir, sampleReport());
  auto status = drawnStatus(dir, page);
  EXPECT_EQ(count(status, "errors"), 0) << status["text"];
  EXPECT_GE(count(status, "canvases"), 5);
  EXPECT_EQ(count(status, "nonblank"), count(status, "canvases"));

  const fs::path shot = fs::path(testing::TempDir()) / "rcvsim_report.png";
  fs::remove(shot);
  test::chromium(dir, "--screenshot='" + shot.string() + "'", page);
  Result<Image> png = readPng(shot.string());
  ASSERT_TRUE(png.ok()) << png.describeErrors() << readText(dir / "chromium.log");
  EXPECT_EQ(png->width, 1280);
  const Rect map = rectOf(status["map-rect"]), header = rectOf(status["header-rect"]);
  ASSERT_GT(map.width, 800) << status["map-rect"];
  ASSERT_LE(map.y + map.height, png->height) << "the map is below the screenshot";
  // the map is drawn: many colours, among them the impacts' red dots
  const Image map_pixels = png->crop(map.x, map.y, map.width, map.height);
  EXPECT_GT(coloursIn(map_pixels), 40u);
  EXPECT_GT(pixelsNear(map_pixels, 0xe5, 0x26, 0x1f, 24), 40);
  // the header's top stripe has the result's colour: green for a success
  const Image stripe = png->crop(header.x + 10, header.y + 1, header.width - 20, 6);
  EXPECT_GT(pixelsNear(stripe, 0x1f, 0x9d, 0x3f, 20), stripe.width * stripe.height * 9 / 10)
      << "see " << shot;
}

TEST(ReportPage, AnEmptyRunStillDrawsWithoutAnError) {
  REQUIRE_CHROMIUM();
  const fs::path dir = scratch("minimal");
  auto status = drawnStatus(dir, writePage(dir, minimalReport()));
  EXPECT_EQ(count(status, "errors"), 0) << status["text"];
  EXPECT_GE(count(status, "canvases"), 5);
  EXPECT_EQ(count(status, "nonblank"), count(status, "canvases"));
}

TEST(ReportPage, AScriptThatThrowsIsCountedAsAnError) {
  REQUIRE_CHROMIUM();
  const fs::path dir = scratch("planted");
  const fs::path page = writePage(dir, sampleReport());
  std::string text = readText(page);
  const size_t body = text.find("<body>");
  ASSERT_NE(body, std::string::npos);
  text.insert(body + 6, "<script>throw new Error(\"planted\")</script>");
  writeText(page, text);
  auto status = drawnStatus(dir, page);
  EXPECT_GE(count(status, "errors"), 1);
  EXPECT_NE(status["text"].find("planted"), std::string::npos) << status["text"];
}

TEST(ReportPage, AMissingTemplateChartJsOrPageChecksIsAnErrorNamingTheFile) {
  const fs::path dir = scratch("missing");
  const std::string page = (dir / "report.html").string();
  const std::string no_template = (dir / "no_template.html").string();
  const Status without_template = writeReportPage(page, sampleReport(), no_template, kChartJs);
  ASSERT_FALSE(without_template.ok());
  EXPECT_NE(without_template.describeErrors().find(no_template), std::string::npos)
      << without_template.describeErrors();
  const std::string no_chart = (dir / "chart.min.js").string();
  const Status without_chart = writeReportPage(page, sampleReport(), kTemplate, no_chart);
  ASSERT_FALSE(without_chart.ok());
  EXPECT_NE(without_chart.describeErrors().find(no_chart), std::string::npos);
  EXPECT_NE(without_chart.describeErrors().find("install libjs-chart.js"), std::string::npos)
      << without_chart.describeErrors();
  // a template copied away from the checks it inlines
  fs::copy_file(kTemplate, dir / "report_template.html");
  const Status without_checks =
      writeReportPage(page, sampleReport(), (dir / "report_template.html").string(), kChartJs);
  ASSERT_FALSE(without_checks.ok());
  EXPECT_NE(without_checks.describeErrors().find((dir / "page_checks.js").string()),
            std::string::npos)
      << without_checks.describeErrors();
  EXPECT_FALSE(fs::exists(page));
}

}  // namespace
}  // namespace rcvsim
