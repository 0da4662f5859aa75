// Times the renderer's passes (internal): the wall time this thread spends submitting each, and
// where the driver has timer queries (GL_TIME_ELAPSED) the time the GPU spends on it, read back
// a few frames later so that asking never waits for the GPU. llvmpipe has the queries but
// rasterises a frame tile by tile, every pass of the tile in turn, so each query spans nearly
// the whole frame: there the GPU times are left out, and `serial` timing (each pass finished
// before the next starts) shows what each pass costs the rasteriser, at the price of the
// overlap between them.
#pragma once

#include <array>
#include <chrono>
#include <vector>

#include "gl.h"
#include "rcvsim/hud/hud.h"

namespace rcvsim::render {

/// The passes of a frame, in the order they run.
enum class Pass : int {
  Scene,     ///< the snapshot made a draw list and uploaded
  Feeds,     ///< last frame's captures read back and sent over the link, arrivals uploaded
  Slots,     ///< the small windows' pictures (drawn last frame) copied into their slots
  MainView,  ///< the active view over the rest of the screen (or its feed's picture)
  Cameras,   ///< the small views into the atlas (and the link's capture of the active one)
  Overlay,   ///< the feeds' slots, the active view's miniature and the overlay's quads
  Ui,        ///< the training layer (Dear ImGui)
  Present,   ///< the screen copied to the window and swapped
};
inline constexpr int kPassCount = 8;

/// The name a pass is shown and written under.
const char* passName(Pass pass);

/// Times the passes of every frame.
class PassTimer {
 public:
  /// `gpu`: use timer queries where the driver has them (not llvmpipe's); `serial`: finish
  /// each pass before timing the next (for profiling).
  PassTimer(bool gpu, bool serial);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  /// Starts a frame.
  void beginFrame();
  /// Ends the pass running and starts `pass`; each pass runs at most once a frame.
  void start(Pass pass);
  /// Ends the pass running and the frame; takes the GPU times of older frames that are ready.
  void endFrame();
  /// Every pass that ran in the last frame, with its CPU time and the newest GPU time known.
  std::vector<PassTime> times() const;
  /// True when the GPU times come from timer queries.
  bool hasGpuTimes() const { return gpu_; }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kFramesInFlight = 4;  // a query is read this many frames after
  void stop();

  bool gpu_ = false;
  bool serial_ = false;
  int running_ = -1;
  Clock::time_point started_;
  std::array<double, kPassCount> cpu_ms_{};
  std::array<bool, kPassCount> ran_{};
  std::array<double, kPassCount> gpu_ms_{};
  // [frame slot][pass]; a slot's `issued` marks the passes whose query was used in it
  std::array<std::array<GLuint, kPassCount>, kFramesInFlight> queries_{};
  std::array<std::array<bool, kPassCount>, kFramesInFlight> issued_{};
  int64_t frame_ = 0;
};

}  // namespace rcvsim::render
