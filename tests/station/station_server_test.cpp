// The station's server and its commands, without a simulation: what it serves and what it
// refuses, the token beyond loopback, commands read strictly with the field named, clients
// bounded in number and time (a client that never reads is dropped, and publishing never waits
// for it), and the lobby's rows of two stations.
#include <gtest/gtest.h>

// the project's headers before httplib.h, whose OpenSSL headers define names Eigen uses
#include "rcvsim/station/station_lobby.h"
#include "rcvsim/station/station_server.h"

#include "../support/headless_chromium.h"
#include "../support/station_client.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::string kPages = RCVSIM_SOURCE_DIR "/assets/station";
const std::vector<std::string> kCameras = {"front", "rear_left"};

std::unique_ptr<StationServer> startStation(StationSettings settings = {}) {
  settings.port = 0;
  settings.page_dir = kPages;
  settings.cameras = kCameras;
  Result<std::unique_ptr<StationServer>> server = StationServer::start(settings);
  EXPECT_TRUE(server.ok()) << server.describeErrors();
  return server ? std::move(server).value() : nullptr;
}

httplib::Client clientOf(const StationServer& server) {
  return test::stationClient(server.port());
}

// ---- commands ----

TEST(StationCommand, EveryKindReadsToItsValues) {
  auto read = [](const std::string& json) {
    Result<InstructorCommand> c = parseStationCommand(json, kCameras);
    EXPECT_TRUE(c.ok()) << json << ": " << c.describeErrors();
    return c ? c.value() : InstructorCommand(InstructorOrder::Pause);
  };
  EXPECT_EQ(std::get<InstructorOrder>(read(R"({"command":"reset"})")),
            InstructorOrder::ResetVehicle);
  const LinkFault dropout =
      *std::get<LinkCommand>(read(R"({"command":"fault","kind":"dropout","duration_s":2})")).fault;
  EXPECT_EQ(dropout.kind, LinkFaultKind::Dropout);
  EXPECT_EQ(dropout.duration_s, 2.0);
  const LinkFault camera =
      *std::get<LinkCommand>(
           read(R"({"command":"fault","kind":"camera_fail","camera":"rear_left"})"))
           .fault;
  EXPECT_EQ(camera.camera, 1);
  const VehicleFault power = std::get<VehicleFault>(
      read(R"({"command":"vehicle_fault","kind":"power","fraction":0.25,"duration_s":10})"));
  EXPECT_EQ(power.kind, VehicleFaultKind::Power);
  EXPECT_EQ(power.fraction, 0.25);
  const VehicleFault track = std::get<VehicleFault>(
      read(R"({"command":"vehicle_fault","kind":"track_drive","side":"right"})"));
  EXPECT_EQ(track.side, 1);
  const WeatherChange weather = std::get<WeatherChange>(
      read(R"({"command":"weather","fog_density":0.03,"time_of_day_h":17.5})"));
  EXPECT_EQ(weather.time_of_day_h, 17.5);
  const InstructorText note = std::get<InstructorText>(read(R"({"command":"note","text":"Good"})"));
  EXPECT_TRUE(note.note);
  EXPECT_EQ(note.text, "Good");
}

TEST(StationCommand, BadOnesNameTheirField) {
  const struct {
    std::string json, field, says;
  } cases[] = {
      {"not json", "", "not JSON"},
      {"[1, 2]", "", "JSON object"},
      {R"({"kind":"dropout"})", "command", "missing"},
      {R"({"command":7})", "command", "string"},
      {R"({"command":"jump"})", "command", "no command"},
      {R"({"command":"pause","now":true})", "now", "not a field"},
      {R"({"command":"fault","kind":"flood"})", "kind", "no fault kind"},
      {R"({"command":"fault","kind":"dropout","duration":2})", "duration", "not a field"},
      {R"({"command":"fault","kind":"dropout","duration_s":"2"})", "duration_s", "number"},
      {R"({"command":"fault","kind":"dropout","duration_s":-1})", "duration_s", "must lie in"},
      {R"({"command":"fault","kind":"camera_fail","camera":"roof"})", "camera", "not one of"},
      {R"({"command":"vehicle_fault","kind":"power","fraction":2})", "fraction", "[0, 1]"},
      {R"({"command":"vehicle_fault","kind":"track_drive","side":"middle"})", "side", "left"},
      {R"({"command":"weather","fog_density":0.01})", "time_of_day_h", "missing"},
      {R"({"command":"message","text":""})", "text", "empty"},
      {R"({"command":"message","text":"two\nlines"})", "text", "control character"},
      {R"({"command":"message","text":")" + std::string(501, 'a') + R"("})", "text", "at most 500"},
  };
  for (const auto& c : cases) {
    Result<InstructorCommand> parsed = parseStationCommand(c.json, kCameras);
    ASSERT_FALSE(parsed.ok()) << c.json;
    EXPECT_EQ(parsed.errors()[0].field, c.field) << c.json;
    EXPECT_NE(parsed.errors()[0].message.find(c.says), std::string::npos)
        << c.json << ": " << parsed.describeErrors();
  }
}

TEST(StationAddress, HostAndPortAreReadStrictly) {
  Result<std::pair<std::string, int>> v6 = parseHostPort("[::1]:8740", "--station");
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6->first, "::1");
  EXPECT_EQ(v6->second, 8740);
  for (const char* bad : {"8740", "host:", ":8740", "host:87x0", "host:70000", "host:-1"}) {
    Result<std::pair<std::string, int>> r = parseHostPort(bad, "--station");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.errors()[0].field, "--station");
  }
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_TRUE(isLoopback("::1"));
  EXPECT_FALSE(isLoopback("0.0.0.0"));
  EXPECT_FALSE(isLoopback("192.168.1.20"));
}

// ---- the server ----

TEST(StationServer, ServesItsPageStateAndFeedsAndNothingElse) {
  auto station = startStation();
  ASSERT_TRUE(station);
  httplib::Client client = clientOf(*station);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("station.js"), std::string::npos);
  EXPECT_EQ(client.Get("/station.js")->status, 200);
  for (const char* outside : {"/lobby.html", "/../station.html", "/station.html", "/etc/passwd",
                              "/api/feed/..%2Fstation.js.jpg"})
    EXPECT_EQ(client.Get(outside)->status, 404) << outside;
  station->publishState(R"({"time_s":1.5})");
  EXPECT_EQ(Json::parse(client.Get("/api/state")->body)["time_s"], 1.5);
  // a known feed without a picture yet: try again; an unknown one: not found
  EXPECT_FALSE(station->feedsWatched());
  EXPECT_EQ(client.Get("/api/feed/main.jpg")->status, 503);
  EXPECT_TRUE(station->feedsWatched()) << "asking for a feed makes the run read them back";
  EXPECT_EQ(client.Get("/api/feed/roof.jpg")->status, 404);
  StationPicture picture{64, 32, std::vector<uint8_t>(64 * 32 * 4, 128)};
  station->publishPicture("front", picture);
  auto jpeg = client.Get("/api/feed/front.jpg");
  ASSERT_EQ(jpeg->status, 200);
  EXPECT_EQ(jpeg->get_header_value("Content-Type"), "image/jpeg");
  ASSERT_GT(jpeg->body.size(), 100u);
  EXPECT_EQ(uint8_t(jpeg->body[0]), 0xff);
  EXPECT_EQ(uint8_t(jpeg->body[1]), 0xd8);
}

TEST(StationServer, ASecondStationOnTheSamePortIsRefusedNamingTheAddress) {
  auto first = startStation();
  ASSERT_TRUE(first);
  StationSettings settings;
  settings.port = first->port();
  settings.page_dir = kPages;
  Result<std::unique_ptr<StationServer>> second = StationServer::start(settings);
  ASSERT_FALSE(second.ok()) << "two stations would share the clients of one port";
  EXPECT_EQ(second.errors()[0].field, "--station");
  EXPECT_NE(second.errors()[0].message.find(std::to_string(first->port())), std::string::npos);
  settings.port = 0;
  settings.page_dir = "/nowhere";
  Result<std::unique_ptr<StationServer>> no_page = StationServer::start(settings);
  ASSERT_FALSE(no_page.ok());
  EXPECT_EQ(no_page.errors()[0].file, "/nowhere/station.html");
}

TEST(StationServer, CommandsAreQueuedInOrderAndBadOnesAnswer400NamingTheField) {
  StationSettings settings;
  settings.max_queued_commands = 3;
  auto station = startStation(settings);
  ASSERT_TRUE(station);
  httplib::Client client = clientOf(*station);
  auto good = client.Post("/api/command", R"({"command":"pause"})", "application/json");
  EXPECT_EQ(good->status, 202);
  auto bad = client.Post("/api/command", R"({"command":"fault","kind":"dropout","duration_s":1e9})",
                         "application/json");
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(Json::parse(bad->body)["field"], "duration_s");
  EXPECT_EQ(
      client.Post("/api/command", R"({"command":"note","text":"one"})", "application/json")->status,
      202);
  EXPECT_EQ(
      client.Post("/api/command", R"({"command":"note","text":"two"})", "application/json")->status,
      202);
  // the run has not taken them: a fourth waits in no queue
  EXPECT_EQ(
      client.Post("/api/command", R"({"command":"note","text":"3"})", "application/json")->status,
      503);
  const std::vector<InstructorCommand> taken = station->takeCommands();
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(std::get<InstructorOrder>(taken[0]), InstructorOrder::Pause);
  EXPECT_EQ(std::get<InstructorText>(taken[2]).text, "two");
  EXPECT_TRUE(station->takeCommands().empty());
  // a body past the limit is refused before it is read
  EXPECT_EQ(client.Post("/api/command", std::string(100000, ' '), "application/json")->status, 413);
}

TEST(StationServer, BeyondLoopbackEveryRequestNeedsTheToken) {
  StationSettings settings;
  settings.host = "0.0.0.0";
  auto station = startStation(settings);
  ASSERT_TRUE(station);
  const std::string token = station->token();
  ASSERT_EQ(token.size(), 32u);
  httplib::Client client = clientOf(*station);  // from loopback: the token is needed all the same
  for (const char* path : {"/", "/station.js", "/api/state", "/api/map", "/api/stream",
                           "/api/feed/main.jpg", "/nowhere"})
    EXPECT_EQ(client.Get(path)->status, 401) << path;
  EXPECT_EQ(client.Post("/api/command", R"({"command":"pause"})", "application/json")->status, 401);
  EXPECT_TRUE(station->takeCommands().empty());
  httplib::Client wrong = clientOf(*station);
  wrong.set_bearer_token_auth(std::string(1, token[0] == '0' ? '1' : '0') + token.substr(1));
  EXPECT_EQ(wrong.Get("/api/state")->status, 401);
  // the page opens from the address the terminal prints; its calls send the header
  EXPECT_EQ(client.Get(("/?token=" + token).c_str())->status, 200);
  EXPECT_EQ(client.Get(("/api/state?token=" + token).c_str())->status, 401);
  httplib::Client right = clientOf(*station);
  right.set_bearer_token_auth(token);
  EXPECT_EQ(right.Get("/api/state")->status, 200);
  EXPECT_EQ(right.Post("/api/command", R"({"command":"pause"})", "application/json")->status, 202);
}

TEST(StationServer, ClientsAreBoundedAndOneThatNeverReadsIsDroppedWithoutSlowingTheRun) {
  StationSettings settings;
  settings.max_clients = 2;
  settings.request_timeout_s = 0.5;
  auto station = startStation(settings);
  ASSERT_TRUE(station);
  const int first = test::openSilentStream(station->port());
  const int second = test::openSilentStream(station->port());
  ASSERT_GE(first, 0);
  ASSERT_GE(second, 0);
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (station->counts().streams < 2 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(station->counts().streams, 2);
  httplib::Client client = clientOf(*station);
  EXPECT_EQ(client.Get("/api/stream")->status, 503) << "a third watcher is one too many";
  EXPECT_EQ(client.Get("/api/state")->status, 200) << "other requests are still answered";
  // the run publishes as fast as it likes; the silent clients' buffers fill, their writes time
  // out, and they are dropped: publishing never waits on them
  const std::string big = "{\"pad\":\"" + std::string(200000, 'x') + "\"}";
  double slowest_ms = 0;
  const auto until = Clock::now() + std::chrono::seconds(3);
  while (Clock::now() < until && station->counts().streams > 0) {
    const auto start = Clock::now();
    station->publishState(big);
    slowest_ms = std::max(slowest_ms,
                          std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(station->counts().streams, 0) << "the silent clients were not dropped in time";
  EXPECT_LT(slowest_ms, 50.0);
  close(first);
  close(second);
  int status = 0;
  client.Get(
      "/api/stream",
      [&](const httplib::Response& res) {
        status = res.status;
        return false;  // the answer's head is enough
      },
      [](const char*, size_t) { return false; });
  EXPECT_EQ(status, 200) << "their places are free again";
}

TEST(StationServer, FiftyClientsAtOnceAreAllAnsweredOrRefused) {
  auto station = startStation();
  ASSERT_TRUE(station);
  station->publishState(R"({"time_s":3})");
  std::atomic<int> answered = 0, refused = 0, failed = 0;
  std::vector<std::thread> clients;
  for (int i = 0; i < 50; ++i)
    clients.emplace_back([&, i] {
      httplib::Client client = clientOf(*station);
      for (int k = 0; k < 10; ++k) {
        auto r = i % 5 == 0 ? client.Post("/api/command", R"({"command":"note","text":"n"})",
                                          "application/json")
                            : client.Get("/api/state");
        if (!r)
          ++failed;
        else if (r->status < 300)
          ++answered;
        else
          ++refused;
      }
    });
  for (std::thread& t : clients) t.join();
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(answered + refused, 500);
  EXPECT_GE(answered, 400);
  EXPECT_LE(station->takeCommands().size(), StationSettings{}.max_queued_commands);
}

// ---- the lobby ----

TEST(StationLobby, ListsEachStationWithItsStateAndOneThatIsDownAsUnreachable) {
  auto a = startStation();
  auto b = startStation();
  ASSERT_TRUE(a && b);
  a->publishState(R"({"trainee":"Ana","exercise":"Yard","phase":"driving","result":"running",
      "time_s":12,"score":80,"objectives":[{"state":"done"},{"state":"current"}],
      "link":{"kind":"off"}})");
  b->publishState(R"({"trainee":"Ben","exercise":"Breach","phase":"paused","result":"running",
      "time_s":40,"score":55,"objectives":[],"link":{"kind":"digital","connected":false}})");
  Result<std::vector<LobbyStation>> stations =
      parseLobbyStations("127.0.0.1:" + std::to_string(a->port()) +
                         ",127.0.0.1:" + std::to_string(b->port()) + ",127.0.0.1:1");
  ASSERT_TRUE(stations.ok()) << stations.describeErrors();
  LobbySettings settings;
  settings.port = 0;
  settings.page_dir = kPages;
  settings.stations = stations.value();
  settings.poll_s = 0.2;
  Result<std::unique_ptr<StationLobby>> lobby = StationLobby::start(settings);
  ASSERT_TRUE(lobby.ok()) << lobby.describeErrors();
  httplib::Client client("127.0.0.1", lobby.value()->port());
  Json rows;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    rows = Json::parse(client.Get("/api/stations")->body);
  } while ((rows.size() < 3 || !rows[0].value("reachable", false)) && Clock::now() < deadline);
  ASSERT_EQ(rows.size(), 3u) << rows.dump();
  EXPECT_EQ(rows[0]["trainee"], "Ana");
  EXPECT_EQ(rows[0]["objectives_done"], 1);
  EXPECT_EQ(rows[0]["url"], "http://127.0.0.1:" + std::to_string(a->port()) + "/");
  EXPECT_EQ(rows[1]["phase"], "paused");
  EXPECT_EQ(rows[1]["score"], 55);
  EXPECT_FALSE(rows[2]["reachable"]);
  // a state that changes shows at the next poll
  b->publishState(R"({"trainee":"Ben","phase":"ended","result":"success","score":91})");
  const auto later = Clock::now() + std::chrono::seconds(5);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    rows = Json::parse(client.Get("/api/stations")->body);
  } while (rows[1]["phase"] != "ended" && Clock::now() < later);
  EXPECT_EQ(rows[1]["result"], "success");
  // the page shows the rows as a browser draws them
  const fs::path dir = fs::path(testing::TempDir()) / "rcvsim_lobby_page";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string dom =
      test::chromiumDom("http://127.0.0.1:" + std::to_string(lobby.value()->port()) + "/",
                        (dir / "profile").string());
  std::map<std::string, std::string> status = test::pageStatus(dom);
  EXPECT_EQ(status["errors"], "0");
  EXPECT_EQ(status["rows"], "3");
  EXPECT_EQ(status["reachable"], "2");
  EXPECT_EQ(status["phases"], "driving,ended,-");
  EXPECT_NE(dom.find("Ana"), std::string::npos);
  for (const char* bad : {"", "host", "a@", "127.0.0.1:99999"})
    EXPECT_FALSE(parseLobbyStations(bad).ok()) << bad;
  Result<std::vector<LobbyStation>> with_token = parseLobbyStations("abc@10.0.0.5:8740");
  ASSERT_TRUE(with_token.ok());
  EXPECT_EQ(with_token.value()[0].token, "abc");
}

}  // namespace
}  // namespace rcvsim
