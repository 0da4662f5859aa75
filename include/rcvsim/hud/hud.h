// The operator's HUD without any graphics API: view cycling, window layout and the overlay's
// rectangles and text, so the renderer only has to fill quads and the logic stays testable.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/snapshot.h"
#include "rcvsim/core/units.h"

namespace rcvsim {

/// A screen rectangle in pixels, origin at the top-left corner; empty when w or h is 0.
struct Rect {
  int x = 0;                                       ///< left edge
  int y = 0;                                       ///< top edge
  int w = 0;                                       ///< width
  int h = 0;                                       ///< height
  bool empty() const { return w <= 0 || h <= 0; }  ///< true when it covers no pixel
};

/// A filled rectangle in screen pixels; colour is RGBA with red in the lowest byte.
struct HudQuad {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< corners (px, top-left origin)
  uint32_t rgba = 0;                     ///< colour, alpha blended
};

// Views are numbered: the vehicle cameras in mount order (the HUD's top row), then these two.
/// Index of the third-person view for a vehicle with `cameras` mounts.
inline int thirdPersonView(int cameras) {
  return cameras;
}
/// Index of the operator's view for a vehicle with `cameras` mounts.
inline int operatorView(int cameras) {
  return cameras + 1;
}
/// Number of views for a vehicle with `cameras` mounts.
inline int viewCount(int cameras) {
  return cameras + 2;
}

/// What the operator has chosen to see; owned by the app, read by the renderer every frame.
struct HudState {
  int active_view = 2;           ///< view filling the screen (2 = front in the default mounts)
  uint32_t slot_mask = 0x3f;     ///< bit per view that has a small window (default: 5 cams + third)
  bool show_frame_time = false;  ///< frame-time readout visible
  bool readout = true;           ///< the readout panel along the bottom (the editor shows none)
};

/// The view `step` places after `active` (negative steps go back), wrapping over `views`.
int cycleView(int active, int step, int views);
/// Applies the next/previous camera and stats-toggle buttons of one control frame.
void applyHudButtons(HudState& state, uint32_t buttons, int views);
/// Slot mask of the benchmark setups "1", "3", "5" and "5+third" (front-centred); 0 if unknown.
uint32_t setupSlotMask(const std::string& setup, int cameras);

/// Where every view goes on screen.
struct HudLayout {
  Rect screen;              ///< the whole frame; the active view fills it
  std::vector<Rect> slots;  ///< small window per view index (empty for a view that has none)
};

/// Height of the readout panel along the bottom edge, its margin included (px).
int readoutPanelHeight(const HudLayout& layout);

/// Vehicle cameras in a row across the top, third person bottom left, operator bottom right.
HudLayout layoutHud(int screen_w, int screen_h, int slot_w, int slot_h, int cameras);

/// The camera row divides the screen's width into this many windows (the paper's Fig. 2), so
/// a camera window of a fifth of the screen keeps the main view's pixel density.
constexpr int kCameraSlotsAcross = 5;

/// Border colour of the active view's (unrendered) slot; its inside is a translucent veil.
constexpr uint32_t kActiveSlotBorder = 0xff20d0ffu;
/// Height (px) of the label strip at the bottom of each slot.
constexpr int kSlotLabelHeight = 12;

/// What one of the renderer's passes took; the frame-time readout (F3) lists them.
struct PassTime {
  std::string name;     ///< "scene", "main view", "cameras", ...
  double cpu_ms = 0.0;  ///< wall time this thread spent submitting it
  /// GPU time from the driver's timer queries (llvmpipe: its rasteriser threads'), a few frames
  /// old; NaN where the driver keeps none
  double gpu_ms = std::nan("");
};

/// Everything the overlay prints; the renderer fills it from the snapshot and its own timing.
struct HudReadout {
  double time_s = 0.0;           ///< simulation clock
  double speed_mps = 0.0;        ///< ground speed along the chassis
  Gear gear = Gear::Normal;      ///< engaged gear
  bool handbrake = false;        ///< handbrake set
  double frame_ms = 0.0;         ///< wall time of the last frame
  std::vector<PassTime> passes;  ///< the last frame's passes, listed above the readout by F3
};

/// Overlay quads (drawn after the view images): slot borders and labels, the active slot's
/// marker, and the readout panel. `names` holds one display name per view.
std::vector<HudQuad> buildHudOverlay(const HudLayout& layout, const HudState& state,
                                     const std::vector<std::string>& names,
                                     const HudReadout& readout);

/// How a camera feed stands on the operator's side of the radio link, for its badge.
struct FeedBadge {
  /// What the badge says.
  enum class Kind : uint8_t {
    Live,      ///< no badge
    Stale,     ///< single-feed mode: not carried; the badge gives the picture's age
    NotSent,   ///< single-feed mode: not carried, and no picture of it came yet
    Waiting,   ///< switched on, waiting for its key frame
    NoSignal,  ///< nothing arrives
  };
  Kind kind = Kind::Live;  ///< what it says
  double age_s = 0.0;      ///< age of the picture shown (s)
};

/// Appends the badges of the vehicle cameras' feeds (index = camera mount): on each slot, and a
/// large one on the main view for the active camera.
void appendFeedBadges(std::vector<HudQuad>& out, const HudLayout& layout, const HudState& state,
                      const std::vector<FeedBadge>& badges);

/// Appends `text` as quads with its top-left at (x, y); `scale` 1 gives 7-px-tall glyphs.
void appendText(std::vector<HudQuad>& out, const std::string& text, float x, float y, float scale,
                uint32_t rgba);
/// Width in pixels `appendText` would use for `text`.
float textWidth(const std::string& text, float scale);

}  // namespace rcvsim
