#include "station_watchers.h"

#include <httplib.h>

#include <chrono>

namespace rcvsim::bench {

StationWatchers::StationWatchers(int port, int count, std::vector<std::string> feeds)
    : port_(port), feeds_(std::move(feeds)) {
  for (int i = 0; i < count; ++i) {
    threads_.emplace_back([this] { client(); });
    threads_.emplace_back([this] { follow(); });
  }
}

// the live stream, as the page follows it, while watching
void StationWatchers::follow() {
  httplib::Client http("127.0.0.1", port_);
  while (!done_) {
    if (!watching_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    http.Get("/api/stream", [this](const char*, size_t) { return watching_ && !done_; });
  }
}

StationWatchers::~StationWatchers() {
  done_ = true;
  for (std::thread& t : threads_) t.join();
}

void StationWatchers::client() {
  using Clock = std::chrono::steady_clock;
  httplib::Client http("127.0.0.1", port_);
  Clock::time_point next_pictures = Clock::now();
  while (!done_) {
    if (!watching_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    const Clock::time_point now = Clock::now();
    if (now >= next_pictures) {
      for (const std::string& feed : feeds_)
        if (auto r = http.Get(("/api/feed/" + feed + ".jpg").c_str()); r && r->status == 200)
          ++pictures_;
      next_pictures = now + std::chrono::milliseconds(200);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace rcvsim::bench
