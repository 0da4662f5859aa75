#include "rcvsim/station/station_lobby.h"
// before httplib.h: OpenSSL's headers it pulls in define names Eigen's templates use
#include "rcvsim/station/station_server.h"

#include <httplib.h>

#include "http_listen.h"

#include <condition_variable>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace rcvsim {

namespace {

using Json = nlohmann::ordered_json;

// a station that does not answer in this long is shown as unreachable until it does
constexpr time_t kStationTimeoutS = 1;

std::string stationUrl(const LobbyStation& s) {
  const bool v6 = s.host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + s.host + "]" : s.host) + ":" + std::to_string(s.port) + "/" +
         (s.token.empty() ? "" : "?token=" + s.token);
}

// the row of one station from its state, or why there is none
Json rowOf(const LobbyStation& station) {
  Json row = {{"address", station.host + ":" + std::to_string(station.port)},
              {"url", stationUrl(station)}};
  httplib::Client client(station.host, station.port);
  client.set_connection_timeout(kStationTimeoutS, 0);
  client.set_read_timeout(kStationTimeoutS, 0);
  if (!station.token.empty()) client.set_bearer_token_auth(station.token);
  const httplib::Result answer = client.Get("/api/state");
  if (!answer || answer->status != 200) {
    row["reachable"] = false;
    row["problem"] = answer ? "answered " + std::to_string(answer->status) : "does not answer";
    return row;
  }
  const Json state = Json::parse(answer->body, nullptr, false);
  if (!state.is_object()) {
    row["reachable"] = false;
    row["problem"] = "its state is not JSON";
    return row;
  }
  int done = 0, goals = 0;
  for (const Json& o : state.value("objectives", Json::array())) {
    if (o.value("optional", false)) continue;
    ++goals;
    done += o.value("state", "") == "done";
  }
  row["reachable"] = true;
  for (const char* key : {"trainee", "exercise", "phase", "result", "attempt", "time_s",
                          "time_left_s", "score", "speed_kmh"})
    row[key] = state.value(key, Json(nullptr));
  row["objectives_done"] = done;
  row["objectives"] = goals;
  row["link"] = state.value("link", Json::object());
  return row;
}

}  // namespace

Result<std::vector<LobbyStation>> parseLobbyStations(const std::string& list) {
  std::vector<LobbyStation> stations;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    LobbyStation station;
    if (const size_t at = item.find('@'); at != std::string::npos) {
      station.token = item.substr(0, at);
      item = item.substr(at + 1);
    }
    Result<std::pair<std::string, int>> where = parseHostPort(item, "--stations");
    if (!where) return where.errors();
    station.host = where->first;
    station.port = where->second;
    stations.push_back(station);
  }
  if (stations.empty())
    return Error{"", 0, 0, "--stations", "names no station (HOST:PORT,HOST:PORT,...)"};
  return stations;
}

struct StationLobby::Impl {
  LobbySettings settings;
  std::string page;
  httplib::Server server;
  std::thread listener;
  std::thread poller;
  int port = 0;
  mutable std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  std::string rows = "[]";

  void poll() {
    std::unique_lock lock(mutex);
    while (!stopping) {
      lock.unlock();
      Json rows_now = Json::array();
      for (const LobbyStation& s : settings.stations) rows_now.push_back(rowOf(s));
      lock.lock();
      rows = rows_now.dump();
      wake.wait_for(lock, std::chrono::duration<double>(settings.poll_s), [&] { return stopping; });
    }
  }
};

Result<std::unique_ptr<StationLobby>> StationLobby::start(const LobbySettings& settings) {
  auto impl = std::make_unique<Impl>();
  impl->settings = settings;
  const std::string name = settings.page_dir + "/lobby.html";
  std::ifstream in(name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Error{name, 0, 0, "", "the lobby's page cannot be read"};
  impl->page = text.str();
  Impl& s = *impl;
  s.server.Get("/", [&s](const httplib::Request&, httplib::Response& res) {
    res.set_content(s.page, "text/html; charset=utf-8");
  });
  s.server.Get("/api/stations", [&s](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(s.mutex);
    res.set_content(s.rows, "application/json");
  });
  s.server.set_read_timeout(2, 0);
  s.server.set_write_timeout(2, 0);
  s.server.set_payload_max_length(1024);
  s.port = bindServer(s.server, settings.host, settings.port);
  if (s.port <= 0)
    return Error{"", 0, 0, "--listen",
                 "cannot listen on " + settings.host + ":" + std::to_string(settings.port) +
                     " (in use, or not an address of this machine)"};
  s.listener = serveInBackground(s.server);
  s.poller = std::thread([&s] { s.poll(); });
  return std::unique_ptr<StationLobby>(new StationLobby(std::move(impl)));
}

StationLobby::StationLobby(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StationLobby::~StationLobby() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  stopServing(impl_->server, impl_->listener);
  if (impl_->poller.joinable()) impl_->poller.join();
}

std::string StationLobby::url() const {
  return "http://" + impl_->settings.host + ":" + std::to_string(impl_->port) + "/";
}

int StationLobby::port() const {
  return impl_->port;
}

std::string StationLobby::stationsJson() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->rows;
}

}  // namespace rcvsim
