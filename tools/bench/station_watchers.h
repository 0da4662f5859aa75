// rcvsim-bench cameras --station N: clients that watch a station as its page does, for the rows
// that measure what watching costs the frame.
#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace rcvsim::bench {

/// `count` clients of the station at `port`: while watching, each follows the live stream of the
/// state and asks for `feeds`' pictures five times a second, as the page does.
class StationWatchers {
 public:
  StationWatchers(int port, int count, std::vector<std::string> feeds);
  ~StationWatchers();
  StationWatchers(const StationWatchers&) = delete;
  StationWatchers& operator=(const StationWatchers&) = delete;
  /// Starts or stops watching (the threads stay, idle).
  void watch(bool on) { watching_ = on; }
  /// Pictures received so far.
  uint64_t pictures() const { return pictures_; }

 private:
  void client();
  void follow();

  int port_;
  std::vector<std::string> feeds_;
  std::atomic<bool> watching_ = false;
  std::atomic<bool> done_ = false;
  std::atomic<uint64_t> pictures_ = 0;
  std::vector<std::thread> threads_;
};

}  // namespace rcvsim::bench
