#include "rcvsim/station/station_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <turbojpeg.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "http_listen.h"
#include "rcvsim/core/quote.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;

// the page's own files, and what they are; nothing else is served from the folder
const std::map<std::string, std::pair<std::string, std::string>> kPageFiles = {
    {"/", {"station.html", "text/html; charset=utf-8"}},
    {"/station.js", {"station.js", "text/javascript; charset=utf-8"}},
    {"/station.css", {"station.css", "text/css; charset=utf-8"}},
};
// a command is a line of JSON: a message of 500 bytes escaped is under 4 KB
constexpr size_t kMaxBodyBytes = 16 * 1024;
// how long a feed stays read back after a client last asked for it
constexpr auto kFeedInterest = std::chrono::seconds(2);
// a JPEG quality that keeps the HUD's text readable at a tenth of the raw size
constexpr int kJpegQuality = 75;
// the live stream sends a comment this often while nothing changes, so a closed client is found
constexpr auto kStreamKeepAlive = std::chrono::seconds(1);

std::string randomToken() {
  std::random_device device;
  std::string token;
  char hex[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(hex, sizeof hex, "%08x", device());
    token += hex;
  }
  return token;
}

void answerError(httplib::Response& res, int status, const std::string& field,
                 const std::string& message) {
  res.status = status;
  Json body = {{"error", message}};
  if (!field.empty()) body["field"] = field;
  res.set_content(body.dump(), "application/json");
}

// a picture wider than this is halved (each 2x2 block averaged) until it is not: the page shows
// the trainee's view some 600 px wide, and a quarter of the pixels is a quarter of the encoding
constexpr int kMaxFeedWidth = 640;

StationPicture halved(const StationPicture& in) {
  StationPicture out{in.width / 2, in.height / 2, {}};
  out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
  const size_t row = size_t(in.width) * 4;
  for (int y = 0; y < out.height; ++y) {
    const uint8_t* a = in.rgba.data() + size_t(2 * y) * row;
    const uint8_t* b = a + row;
    uint8_t* o = out.rgba.data() + size_t(y) * size_t(out.width) * 4;
    for (int x = 0; x < out.width; ++x, a += 8, b += 8, o += 4)
      for (int c = 0; c < 4; ++c) o[c] = uint8_t((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) / 4);
  }
  return out;
}

std::string encodeJpeg(const StationPicture& full) {
  StationPicture small;
  const StationPicture* picture = &full;
  while (picture->width > kMaxFeedWidth) {
    small = halved(*picture);
    picture = &small;
  }
  tjhandle compressor = tjInitCompress();
  if (!compressor) return "";
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  std::string out;
  if (tjCompress2(compressor, picture->rgba.data(), picture->width, picture->width * 4,
                  picture->height, TJPF_RGBX, &buffer, &size, TJSAMP_420, kJpegQuality,
                  TJFLAG_FASTDCT) == 0)
    out.assign(reinterpret_cast<const char*>(buffer), size);
  tjFree(buffer);
  tjDestroy(compressor);
  return out;
}

// a feed's latest picture and its JPEG, encoded by the first client that asks for it
struct Feed {
  std::shared_ptr<const StationPicture> picture;  // shared, so a client encodes it unlocked
  uint64_t serial = 0;
  std::string jpeg;
  uint64_t jpeg_serial = 0;
};

}  // namespace

bool isLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

Result<std::pair<std::string, int>> parseHostPort(const std::string& text,
                                                  const std::string& flag) {
  const size_t colon = text.rfind(':');
  std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  const std::string port_text = colon == std::string::npos ? "" : text.substr(colon + 1);
  int port = -1;
  try {
    size_t used = 0;
    port = std::stoi(port_text, &used);
    if (used != port_text.size()) port = -1;
  } catch (const std::exception&) {
    port = -1;
  }
  if (host.empty() || port < 0 || port > 65535)
    return Error{"", 0, 0, flag, quote(text) + " is not HOST:PORT (e.g. 127.0.0.1:8740)"};
  return std::pair{host, port};
}

struct StationServer::Impl {
  StationSettings settings;
  std::string token;
  std::map<std::string, std::string> page;  // path -> contents
  httplib::Server server;
  std::thread listener;
  int port = 0;

  mutable std::mutex mutex;
  std::condition_variable state_changed;
  std::string state = "{}";
  uint64_t state_serial = 0;
  std::string map = "{}";
  std::map<std::string, Feed> feeds;
  std::deque<InstructorCommand> commands;
  Clock::time_point feeds_wanted_until;
  StationCounts counts;
  bool stopping = false;

  // the header on every request; a browser opening the page cannot send one, so the page's own
  // files also take the token in the address (?token=), as the terminal prints it
  bool authorised(const httplib::Request& req) const {
    if (token.empty() || req.get_header_value("Authorization") == "Bearer " + token) return true;
    return kPageFiles.contains(req.path) && req.get_param_value("token") == token;
  }
  void routes();
  void serveStream(httplib::Response& res);
  void serveFeed(const std::string& name, httplib::Response& res);
  void acceptCommand(const httplib::Request& req, httplib::Response& res);
};

void StationServer::Impl::routes() {
  // every request needs the token beyond loopback, whatever its path
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req)) {
      res.set_header("WWW-Authenticate", "Bearer");
      answerError(res, 401, "Authorization", "this station needs its token: Bearer TOKEN");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server.set_logger([this](const httplib::Request&, const httplib::Response& res) {
    std::lock_guard lock(mutex);
    ++counts.requests;
    counts.refused += res.status >= 400;
  });
  for (const auto& [path, file] : kPageFiles) {
    const std::string type = file.second;
    server.Get(path, [this, path = path, type](const httplib::Request&, httplib::Response& res) {
      res.set_content(page.at(path), type);
    });
  }
  server.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(mutex);
    res.set_content(state, "application/json");
  });
  server.Get("/api/map", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(mutex);
    res.set_content(map, "application/json");
  });
  server.Get("/api/stream",
             [this](const httplib::Request&, httplib::Response& res) { serveStream(res); });
  server.Get(R"(/api/feed/([A-Za-z0-9_-]{1,40})\.jpg)",
             [this](const httplib::Request& req, httplib::Response& res) {
               serveFeed(req.matches[1], res);
             });
  server.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
    acceptCommand(req, res);
  });
  server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) answerError(res, 404, "", "no such page: " + quote(req.path));
    if (res.status == 413) answerError(res, 413, "", "the body is too large");
  });
}

// server-sent events: each new state as it is published. A stream is a watching client: it holds
// one of the clients' places (and a thread) for as long as it is open.
void StationServer::Impl::serveStream(httplib::Response& res) {
  {
    std::lock_guard lock(mutex);
    if (counts.streams >= settings.max_clients) {
      answerError(res, 503, "",
                  "the station serves at most " + std::to_string(settings.max_clients) +
                      " clients at once");
      return;
    }
    ++counts.streams;
  }
  res.set_header("Cache-Control", "no-store");
  res.set_chunked_content_provider(
      "text/event-stream",
      [this, sent = uint64_t(0)](size_t, httplib::DataSink& sink) mutable {
        std::string event;
        {
          std::unique_lock lock(mutex);
          state_changed.wait_for(lock, kStreamKeepAlive,
                                 [&] { return stopping || state_serial != sent; });
          if (stopping) return false;
          if (state_serial != sent) {
            sent = state_serial;
            event = "data: " + state + "\n\n";
          }
        }
        if (event.empty()) event = ": still here\n\n";
        return sink.is_writable() && sink.write(event.data(), event.size());
      },
      [this](bool) {
        std::lock_guard lock(mutex);
        --counts.streams;
      });
}

void StationServer::Impl::serveFeed(const std::string& name, httplib::Response& res) {
  std::unique_lock lock(mutex);
  feeds_wanted_until = Clock::now() + kFeedInterest;
  const auto it = feeds.find(name);
  if (it == feeds.end() || it->second.serial == 0) {
    const bool known =
        name == "main" || name == "cameras" ||
        std::find(settings.cameras.begin(), settings.cameras.end(), name) != settings.cameras.end();
    if (!known) {
      answerError(res, 404, "feed",
                  "no feed " + quote(name) + ": main, cameras or a camera's name");
      return;
    }
    // the run reads the feeds back from the next frame on, now that somebody watches
    res.set_header("Retry-After", "1");
    answerError(res, 503, "feed", "no picture of " + quote(name) + " yet (is the run rendering?)");
    return;
  }
  Feed& feed = it->second;
  if (feed.jpeg_serial != feed.serial) {
    // encoded outside the lock: the run may publish the next picture meanwhile
    const std::shared_ptr<const StationPicture> picture = feed.picture;
    const uint64_t serial = feed.serial;
    lock.unlock();
    std::string jpeg = encodeJpeg(*picture);
    lock.lock();
    Feed& now = feeds[name];
    if (now.jpeg_serial < serial) {
      now.jpeg = std::move(jpeg);
      now.jpeg_serial = serial;
    }
  }
  res.set_header("Cache-Control", "no-store");
  res.set_content(feeds[name].jpeg, "image/jpeg");
}

void StationServer::Impl::acceptCommand(const httplib::Request& req, httplib::Response& res) {
  Result<InstructorCommand> command = parseStationCommand(req.body, settings.cameras);
  if (!command) {
    const Error& e = command.errors().front();
    answerError(res, 400, e.field, e.field.empty() ? e.message : e.field + " " + e.message);
    return;
  }
  std::lock_guard lock(mutex);
  if (commands.size() >= settings.max_queued_commands) {
    answerError(res, 503, "", "the run has not taken the commands before this one yet");
    return;
  }
  commands.push_back(std::move(command).value());
  ++counts.commands;
  res.status = 202;
  res.set_content(Json{{"accepted", true}}.dump(), "application/json");
}

Result<std::unique_ptr<StationServer>> StationServer::start(const StationSettings& settings) {
  auto impl = std::make_unique<Impl>();
  impl->settings = settings;
  if (!isLoopback(settings.host)) impl->token = randomToken();
  for (const auto& [path, file] : kPageFiles) {
    const std::string name = settings.page_dir + "/" + file.first;
    std::ifstream in(name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) return Error{name, 0, 0, "", "the station page's file cannot be read"};
    impl->page[path] = text.str();
  }
  Impl& s = *impl;
  // a thread per watching client's stream, and a few for their other requests
  const int threads = std::max(1, settings.max_clients) + 4;
  s.server.new_task_queue = [threads] { return new httplib::ThreadPool(size_t(threads)); };
  const auto timeout = std::chrono::duration<double>(settings.request_timeout_s);
  const auto micro = std::chrono::duration_cast<std::chrono::microseconds>(timeout);
  s.server.set_read_timeout(micro);
  s.server.set_write_timeout(micro);
  // one request a connection: a connection kept alive holds a thread while it idles, and a
  // client whose idle connection was closed under it loses its next request (50 clients at once
  // lost 4 of 500 so)
  s.server.set_keep_alive_max_count(1);
  s.server.set_payload_max_length(kMaxBodyBytes);
  s.routes();
  s.port = bindServer(s.server, settings.host, settings.port);
  if (s.port <= 0)
    return Error{"", 0, 0, "--station",
                 "cannot listen on " + settings.host + ":" + std::to_string(settings.port) +
                     " (in use, or not an address of this machine)"};
  s.listener = serveInBackground(s.server);
  return std::unique_ptr<StationServer>(new StationServer(std::move(impl)));
}

StationServer::StationServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StationServer::~StationServer() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->state_changed.notify_all();
  stopServing(impl_->server, impl_->listener);
}

namespace {

// what a browser on another machine opens for a server listening on every address: this
// machine's first address beyond loopback (0.0.0.0 is no address to open)
std::string reachableHost(const std::string& host) {
  if (host != "0.0.0.0" && host != "::") return host;
  std::string found = host;
  ifaddrs* all = nullptr;
  if (getifaddrs(&all) != 0) return found;
  for (const ifaddrs* i = all; i; i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET || (i->ifa_flags & IFF_LOOPBACK))
      continue;
    char text[INET_ADDRSTRLEN];
    const auto* address = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if (inet_ntop(AF_INET, &address->sin_addr, text, sizeof text)) {
      found = text;
      break;
    }
  }
  freeifaddrs(all);
  return found;
}

}  // namespace

std::string StationServer::url() const {
  const std::string host = reachableHost(impl_->settings.host);
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(impl_->port) + "/";
}

int StationServer::port() const {
  return impl_->port;
}

const std::string& StationServer::token() const {
  return impl_->token;
}

void StationServer::publishState(std::string json) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->state = std::move(json);
    ++impl_->state_serial;
  }
  impl_->state_changed.notify_all();
}

void StationServer::publishMap(std::string json) {
  std::lock_guard lock(impl_->mutex);
  impl_->map = std::move(json);
}

void StationServer::publishPicture(const std::string& feed, StationPicture picture) {
  auto shared = std::make_shared<const StationPicture>(std::move(picture));
  std::lock_guard lock(impl_->mutex);
  Feed& f = impl_->feeds[feed];
  f.picture = std::move(shared);
  ++f.serial;
}

bool StationServer::feedsWatched() const {
  std::lock_guard lock(impl_->mutex);
  return Clock::now() < impl_->feeds_wanted_until;
}

std::vector<InstructorCommand> StationServer::takeCommands() {
  std::lock_guard lock(impl_->mutex);
  std::vector<InstructorCommand> out(std::make_move_iterator(impl_->commands.begin()),
                                     std::make_move_iterator(impl_->commands.end()));
  impl_->commands.clear();
  return out;
}

StationCounts StationServer::counts() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counts;
}

}  // namespace rcvsim
