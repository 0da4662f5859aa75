#include "rcvsim/hud/hud.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace rcvsim {

int cycleView(int active, int step, int views) {
  if (views <= 0) return 0;
  return ((active + step) % views + views) % views;
}

void applyHudButtons(HudState& state, uint32_t buttons, int views) {
  if (buttons & kButtonNextCamera) state.active_view = cycleView(state.active_view, 1, views);
  if (buttons & kButtonPrevCamera) state.active_view = cycleView(state.active_view, -1, views);
  if (buttons & kButtonToggleStats) state.show_frame_time = !state.show_frame_time;
}

uint32_t setupSlotMask(const std::string& setup, int cameras) {
  const int front = cameras / 2;
  auto span = [&](int half) {
    uint32_t mask = 0;
    for (int i = std::max(0, front - half); i <= std::min(cameras - 1, front + half); ++i)
      mask |= 1u << i;
    return mask;
  };
  if (setup == "1") return span(0);
  if (setup == "3") return span(1);
  if (setup == "5") return span(2);
  if (setup == "5+third") return span(2) | 1u << thirdPersonView(cameras);
  return 0;
}

HudLayout layoutHud(int screen_w, int screen_h, int slot_w, int slot_h, int cameras) {
  HudLayout layout;
  layout.screen = {0, 0, screen_w, screen_h};
  layout.slots.resize(viewCount(cameras));
  const int row_x = (screen_w - cameras * slot_w) / 2;
  for (int i = 0; i < cameras; ++i) layout.slots[i] = {row_x + i * slot_w, 0, slot_w, slot_h};
  layout.slots[thirdPersonView(cameras)] = {0, screen_h - slot_h, slot_w, slot_h};
  layout.slots[operatorView(cameras)] = {screen_w - slot_w, screen_h - slot_h, slot_w, slot_h};
  return layout;
}

void appendText(std::vector<HudQuad>& out, const std::string& text, float x, float y, float scale,
                uint32_t rgba) {
  // stb_easy_font emits axis-aligned quads of 64 bytes; '8' and '0' take up to 14 each.
  std::vector<char> buffer(text.size() * 1024 + 64);
  std::string copy = text;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32);
    out.push_back(
        {x + v0[0] * scale, y + v0[1] * scale, x + v2[0] * scale, y + v2[1] * scale, rgba});
  }
}

float textWidth(const std::string& text, float scale) {
  std::string copy = text;
  return static_cast<float>(stb_easy_font_width(copy.data())) * scale;
}

namespace {

constexpr uint32_t kPanel = 0x99000000u;  // translucent black behind text
constexpr uint32_t kText = 0xffffffffu;
constexpr uint32_t kWarning = 0xff3050ffu;  // handbrake in red
constexpr uint32_t kSlotFrame = 0xff202020u;
constexpr uint32_t kActiveVeil = 0x99000000u;  // 60 % black: the feed's last image, dimmed

void frameRect(std::vector<HudQuad>& out, const Rect& r, float t, uint32_t rgba) {
  const float x0 = r.x, y0 = r.y, x1 = r.x + r.w, y1 = r.y + r.h;
  out.push_back({x0, y0, x1, y0 + t, rgba});
  out.push_back({x0, y1 - t, x1, y1, rgba});
  out.push_back({x0, y0 + t, x0 + t, y1 - t, rgba});
  out.push_back({x1 - t, y0 + t, x1, y1 - t, rgba});
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

}  // namespace

int readoutPanelHeight(const HudLayout& layout) {
  const int scale = std::max(1, int(std::lround(layout.screen.h / 360.0)));
  return 17 * scale;  // 7 px letters, 4 px padding above and below, 2 px off the edge
}

namespace {

// One line above the readout, centred on `centre_x` and ending at `bottom`: each pass's CPU
// time and, where the driver keeps one, its GPU time after a slash ("MAIN VIEW 3.1/5.2"). Its
// letters a size under the readout's, so that it fits between the third person's window and
// the map.
void appendPassTimes(std::vector<HudQuad>& out, const std::vector<PassTime>& passes, float centre_x,
                     float bottom, float readout_scale) {
  const float scale = std::max(1.0f, readout_scale - 1.0f);
  std::string text = "CPU/GPU MS";
  char part[64];
  for (const PassTime& p : passes) {
    if (std::isnan(p.gpu_ms))
      std::snprintf(part, sizeof part, "   %s %.1f", upper(p.name).c_str(), p.cpu_ms);
    else
      std::snprintf(part, sizeof part, "   %s %.1f/%.1f", upper(p.name).c_str(), p.cpu_ms,
                    p.gpu_ms);
    text += part;
  }
  const float pad = 4 * scale;
  const float w = textWidth(text, scale) + 2 * pad;
  const float h = 7 * scale + 2 * pad;
  const float x = centre_x - 0.5f * w, y = bottom - h - 2 * scale;
  out.push_back({x, y, x + w, y + h, kPanel});
  appendText(out, text, x + pad, y + pad, scale, kText);
}

}  // namespace

std::vector<HudQuad> buildHudOverlay(const HudLayout& layout, const HudState& state,
                                     const std::vector<std::string>& names,
                                     const HudReadout& readout) {
  std::vector<HudQuad> out;
  for (size_t v = 0; v < layout.slots.size(); ++v) {
    const Rect& r = layout.slots[v];
    if (r.empty() || !(state.slot_mask & (1u << v))) continue;
    if (static_cast<int>(v) == state.active_view) {
      out.push_back({float(r.x), float(r.y), float(r.x + r.w), float(r.y + r.h), kActiveVeil});
      frameRect(out, r, 2, kActiveSlotBorder);
      const float scale = r.h >= 100 ? 2.0f : 1.0f;
      // the short form where the long one would spill out of a small slot
      const std::string note =
          textWidth("ON MAIN VIEW", scale) + 4 <= float(r.w) ? "ON MAIN VIEW" : "MAIN";
      appendText(out, note, float(r.x) + 0.5f * (float(r.w) - textWidth(note, scale)),
                 float(r.y) + 0.5f * float(r.h) - 4 * scale, scale, kActiveSlotBorder);
    } else {
      frameRect(out, r, 1, kSlotFrame);
    }
    const float label_y = float(r.y + r.h - kSlotLabelHeight);
    const std::string label = v < names.size() ? upper(names[v]) : "";
    out.push_back({float(r.x + 1), label_y, float(r.x) + textWidth(label, 1) + 5,
                   float(r.y + r.h - 1), kPanel});
    appendText(out, label, float(r.x + 3), label_y + 2, 1, kText);
  }

  if (!state.readout) return out;
  // readout panel, bottom centre: camera | speed | gear | brake | clock (+ frame time)
  const float scale = float(std::max(1, int(std::lround(layout.screen.h / 360.0))));
  char line[160];
  const int minutes = static_cast<int>(readout.time_s / 60.0);
  std::snprintf(line, sizeof line, "%s   %5.1f km/h   GEAR %s   %02d:%04.1f",
                state.active_view >= 0 && size_t(state.active_view) < names.size()
                    ? upper(names[state.active_view]).c_str()
                    : "?",
                displayedKmh(readout.speed_mps), readout.gear == Gear::Low ? "LOW" : "NORMAL",
                minutes, readout.time_s - 60.0 * minutes);
  std::string text = line;
  const std::string brake = readout.handbrake ? "   HANDBRAKE" : "";
  if (state.show_frame_time) {
    std::snprintf(line, sizeof line, "   %.1f ms", readout.frame_ms);
    text += line;
  }
  const float pad = 4 * scale;
  const float w = textWidth(text + brake, scale) + 2 * pad;
  const float h = 7 * scale + 2 * pad;
  const float x = 0.5f * (layout.screen.w - w);
  const float y = float(layout.screen.h - readoutPanelHeight(layout));
  out.push_back({x, y, x + w, y + h, kPanel});
  appendText(out, text, x + pad, y + pad, scale, kText);
  if (!brake.empty())
    appendText(out, brake, x + pad + textWidth(text, scale), y + pad, scale, kWarning);
  if (state.show_frame_time && !readout.passes.empty())
    appendPassTimes(out, readout.passes, 0.5f * layout.screen.w, y, scale);
  return out;
}

namespace {

// the badge's words: "NO SIGNAL", "KEY FRAME", "3.2 S OLD"
std::string badgeText(const FeedBadge& badge) {
  char text[32];
  switch (badge.kind) {
    case FeedBadge::Kind::Live:
      return "";
    case FeedBadge::Kind::Stale:
      std::snprintf(text, sizeof text, "%.1f S OLD", badge.age_s);
      return text;
    case FeedBadge::Kind::NotSent:
      return "NOT SENT";
    case FeedBadge::Kind::Waiting:
      return "KEY FRAME";
    case FeedBadge::Kind::NoSignal:
      return "NO SIGNAL";
  }
  return "";
}

void appendBadge(std::vector<HudQuad>& out, const std::string& text, float cx, float cy,
                 float scale, uint32_t colour) {
  const float pad = 3 * scale, w = textWidth(text, scale) + 2 * pad, h = 7 * scale + 2 * pad;
  out.push_back({cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2, 0xc0000000u});
  appendText(out, text, cx - w / 2 + pad, cy - h / 2 + pad, scale, colour);
}

}  // namespace

void appendFeedBadges(std::vector<HudQuad>& out, const HudLayout& layout, const HudState& state,
                      const std::vector<FeedBadge>& badges) {
  for (size_t v = 0; v < badges.size() && v < layout.slots.size(); ++v) {
    const std::string text = badgeText(badges[v]);
    if (text.empty()) continue;
    const uint32_t colour = badges[v].kind == FeedBadge::Kind::NoSignal ? kWarning : kText;
    if (int(v) == state.active_view) {
      // the main view: large, in the middle, as a monitor shows a lost feed
      const float scale = float(std::max(2, int(std::lround(layout.screen.h / 180.0))));
      appendBadge(out, text, 0.5f * float(layout.screen.w), 0.5f * float(layout.screen.h), scale,
                  colour);
      continue;
    }
    const Rect& r = layout.slots[v];
    if (r.empty() || !(state.slot_mask & (1u << v))) continue;
    appendBadge(out, text, float(r.x) + 0.5f * float(r.w), float(r.y) + 0.45f * float(r.h),
                r.h >= 100 ? 2.0f : 1.0f, colour);
  }
}

}  // namespace rcvsim
