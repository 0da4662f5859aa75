// The panels over the HUD while driving: objectives and time, the way to the current goal, the
// map, the tilt gauge, prompts, messages and the status chips.
#include <cmath>
#include <cstdio>

#include "ui_style.h"

namespace rcvsim::ui {

namespace {

constexpr float kPi = float(M_PI);

ImVec2 operator+(ImVec2 a, ImVec2 b) {
  return {a.x + b.x, a.y + b.y};
}
ImVec2 operator*(ImVec2 a, float k) {
  return {a.x * k, a.y * k};
}

// a unit vector on screen for a bearing (deg, 0 up, + clockwise)
ImVec2 screenDirection(double bearing_deg) {
  const float a = float(bearing_deg) * kPi / 180.0f;
  return {std::sin(a), -std::cos(a)};
}

// an arrow of `size` px centred on `centre`, pointing along the bearing
void drawArrow(ImDrawList* list, ImVec2 centre, float size, double bearing_deg, ImU32 colour) {
  const ImVec2 ahead = screenDirection(bearing_deg), side = {-ahead.y, ahead.x};
  const ImVec2 tip = centre + ahead * (0.5f * size);
  const ImVec2 back = centre + ahead * (-0.5f * size);
  list->AddTriangleFilled(tip, back + side * (0.4f * size), back + side * (-0.4f * size), colour);
}

// the state marker before an objective's line: a box, a triangle, a tick or a cross
void drawStateMarker(ImDrawList* list, ImVec2 at, float size, const ObjectiveSnapshot& o) {
  const ImU32 c = stateColour(o.state);
  const ImVec2 a = at, b = at + ImVec2(size, size), mid = at + ImVec2(size / 2, size / 2);
  switch (o.state) {
    case ObjectiveState::Pending:
      if (o.limit)
        list->AddCircle(mid, size / 2, c, 16, 1.5f);
      else
        list->AddRect(a, b, c, 2.0f, 0, 1.5f);
      break;
    case ObjectiveState::Current:
      list->AddTriangleFilled(a, at + ImVec2(size, size / 2), at + ImVec2(0, size), c);
      break;
    case ObjectiveState::Done:
      list->AddLine(at + ImVec2(0, size * 0.55f), at + ImVec2(size * 0.4f, size), c, 2.5f);
      list->AddLine(at + ImVec2(size * 0.4f, size), at + ImVec2(size, 0), c, 2.5f);
      break;
    case ObjectiveState::Failed:
      list->AddLine(a, b, c, 2.5f);
      list->AddLine(at + ImVec2(size, 0), at + ImVec2(0, size), c, 2.5f);
      break;
  }
}

std::string objectiveLine(const ObjectiveSnapshot& o) {
  std::string text = o.description;
  if (o.optional) text += "  (optional)";
  if (o.settled_time >= 0 && (o.done() || o.failed()) && !o.limit)
    text += "  " + formatClock(o.settled_time);
  return text;
}

}  // namespace

ImU32 stateColour(ObjectiveState state, bool no_go) {
  // the world's markers use the same colours, so a line and its beacon always agree
  if (no_go && state != ObjectiveState::Done) return colour(kNoGoZoneRgba);
  switch (state) {
    case ObjectiveState::Pending:
      return colour(kObjectivePendingRgba);
    case ObjectiveState::Current:
      return colour(kObjectiveCurrentRgba);
    case ObjectiveState::Done:
      return colour(kObjectiveDoneRgba);
    case ObjectiveState::Failed:
      return colour(kObjectiveFailedRgba);
  }
  return kText;
}

int cameraRowBottom(const HudLayout& layout) {
  int bottom = 0;
  for (const Rect& r : layout.slots)
    if (!r.empty() && r.y < layout.screen.h / 2) bottom = std::max(bottom, r.y + r.h);
  return bottom;
}

void drawObjectivesPanel(const SimSnapshot& snap, const HudLayout& layout) {
  const float m = margin(layout);
  ImGui::SetNextWindowPos(ImVec2(m, float(cameraRowBottom(layout)) + m));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const float width = 0.33f * float(layout.screen.w);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(width, 1e6f));
  if (ImGui::Begin("##objectives", nullptr, kPanelFlags)) {
    ImGui::PushFont(font(UiFont::Heading));
    if (snap.time_limit > 0) {
      const double left = snap.time_limit - snap.time;
      ImGui::TextColored(ImColor(left < 60 ? kWarning : kText), "TIME LEFT  %s",
                         formatClock(left).c_str());
    } else {
      ImGui::Text("TIME  %s", formatClock(snap.time).c_str());
    }
    ImGui::PopFont();
    const float size = ImGui::GetTextLineHeight() * 0.7f;
    for (const ObjectiveSnapshot& o : snap.objectives) {
      const ImVec2 at = ImGui::GetCursorScreenPos();
      drawStateMarker(ImGui::GetWindowDrawList(), at + ImVec2(0, 0.15f * size), size, o);
      ImGui::SetCursorScreenPos(at + ImVec2(size * 1.6f, 0));
      ImGui::PushTextWrapPos(width - ImGui::GetStyle().WindowPadding.x);
      ImGui::TextColored(ImColor(o.state == ObjectiveState::Pending ? kDim : stateColour(o.state)),
                         "%s", objectiveLine(o).c_str());
      ImGui::PopTextWrapPos();
    }
  }
  ImGui::End();
}

void drawGuidancePanel(const SimSnapshot& snap, const HudLayout& layout) {
  const std::optional<Guidance> g = currentGuidance(snap);
  if (!g || snap.run_state != RunState::Running) return;
  const float m = margin(layout);
  ImGui::SetNextWindowPos(ImVec2(0.5f * float(layout.screen.w), float(cameraRowBottom(layout)) + m),
                          ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const float width = 0.3f * float(layout.screen.w);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(width, 1e6f));
  if (ImGui::Begin("##guidance", nullptr, kPanelFlags)) {
    const float size = ImGui::GetTextLineHeight() * 2.0f;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->AddCircle(at + ImVec2(size / 2, size / 2), size / 2, withAlpha(kText, 0.5f), 24, 1.5f);
    drawArrow(list, at + ImVec2(size / 2, size / 2), size * 0.7f, g->bearing_deg,
              stateColour(ObjectiveState::Current));
    ImGui::Dummy(ImVec2(size, size));
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::PushTextWrapPos(width - ImGui::GetStyle().WindowPadding.x);
    ImGui::TextColored(ImColor(stateColour(ObjectiveState::Current)), "%s", g->what.c_str());
    ImGui::PopTextWrapPos();
    const double b = g->bearing_deg;
    char way[64];
    if (std::abs(b) < 5)
      std::snprintf(way, sizeof way, "straight ahead");
    else if (std::abs(b) > 175)
      std::snprintf(way, sizeof way, "behind");
    else
      std::snprintf(way, sizeof way, "%.0f%s %s", std::abs(b), "\xc2\xb0",
                    b > 0 ? "right" : "left");
    ImGui::PushFont(font(UiFont::Heading));
    ImGui::Text("%.0f m   %s", g->distance_m, way);
    ImGui::PopFont();
    ImGui::EndGroup();
  }
  ImGui::End();
}

}  // namespace rcvsim::ui

namespace rcvsim::ui {

namespace {

// how long a message stays, and the last part of it in which it fades (simulation s)
constexpr double kMessageFade = 1.0;

// "E" drawn as a key cap, then the rest of the prompt
void drawPrompt(const std::string& prompt) {
  const size_t gap = prompt.find("  ");
  const std::string key = prompt.substr(0, gap), rest = prompt.substr(gap + 2);
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos(), size = ImGui::CalcTextSize(key.c_str());
  const float pad = 4.0f;
  list->AddRectFilled(at, ImVec2(at.x + size.x + 2 * pad, at.y + size.y + 2), kText, 3.0f);
  list->AddText(ImVec2(at.x + pad, at.y + 1), IM_COL32(10, 10, 10, 255), key.c_str());
  ImGui::Dummy(ImVec2(size.x + 2 * pad, size.y + 2));
  ImGui::SameLine();
  ImGui::TextUnformatted(rest.c_str());
}

}  // namespace

void drawPromptsAndMessages(const SimSnapshot& snap, const HudLayout& layout,
                            const SessionInfo& info,
                            const std::vector<TrainingUi::Message>& messages) {
  const std::vector<std::string> prompts = holdPrompts(snap.hold, info);
  std::vector<const TrainingUi::Message*> shown;
  for (const TrainingUi::Message& msg : messages)
    if (snap.time - msg.time < msg.seconds) shown.push_back(&msg);
  if (prompts.empty() && shown.empty()) return;
  // above the readout strip at the bottom of the main view
  const float bottom = float(layout.screen.h) - 2.5f * ImGui::GetTextLineHeightWithSpacing();
  ImGui::SetNextWindowPos(ImVec2(0.5f * float(layout.screen.w), bottom), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  if (ImGui::Begin("##prompts", nullptr, kPanelFlags)) {
    // a long message wraps at 60 % of the screen instead of running off it
    ImGui::PushTextWrapPos(0.6f * float(layout.screen.w));
    for (const TrainingUi::Message* msg : shown) {
      const double age = snap.time - msg->time;
      const float alpha = float(std::min(1.0, (msg->seconds - age) / kMessageFade));
      ImGui::TextColored(ImColor(withAlpha(msg->bad ? kWarning : kText, alpha)), "%s",
                         msg->text.c_str());
    }
    ImGui::PopTextWrapPos();
    ImGui::PushFont(font(UiFont::Heading));
    for (const std::string& prompt : prompts) drawPrompt(prompt);
    ImGui::PopFont();
  }
  ImGui::End();
}

// the link's quality as bars and figures; LINK LOST and the failsafe blink, as they must be seen
void drawLinkStatus(const SimSnapshot& snap) {
  const LinkSnapshot& link = snap.link;
  const bool blink = std::fmod(snap.time, 0.5) < 0.3;
  ImGui::PushFont(font(UiFont::Heading));
  if (!link.connected) {
    ImGui::TextColored(ImColor(withAlpha(kDanger, blink ? 1.0f : 0.35f)), "LINK LOST");
  } else {
    const ImU32 tone = link.quality > 0.6 ? kGood : link.quality > 0.25 ? kWarning : kDanger;
    ImGui::TextColored(ImColor(tone), "LINK %3.0f %%", 100 * link.quality);
  }
  ImGui::PopFont();
  ImGui::SameLine();
  // five bars, as a radio shows its signal
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight() * 1.2f;
  for (int i = 0; i < 5; ++i) {
    const bool lit = link.connected && link.quality > 0.2 * i;
    const float bar = h * float(i + 1) / 5.0f, x = at.x + float(i) * 6.0f;
    list->AddRectFilled(ImVec2(x, at.y + h - bar), ImVec2(x + 4.0f, at.y + h),
                        lit ? kText : withAlpha(kDim, 0.35f));
  }
  ImGui::Dummy(ImVec2(32.0f, h));
  // an analogue picture has no delay and no bit rate: the figures are its command link's
  if (link.settings.kind == LinkKind::Analogue)
    ImGui::TextColored(ImColor(kDim), "analogue video  commands %.0f ms  loss %.0f %%",
                       link.settings.latency_ms, 100 * link.loss);
  else
    ImGui::TextColored(ImColor(kDim), "%s  %.0f ms  %.0f kbit/s  loss %.0f %%",
                       linkKindName(link.settings.kind), link.settings.latency_ms,
                       link.bandwidth_bps / 1000, 100 * link.loss);
  if (link.control_stopped) {
    ImGui::PushFont(font(UiFont::Heading));
    ImGui::TextColored(ImColor(withAlpha(kDanger, blink ? 1.0f : 0.35f)), "FAILSAFE STOP");
    ImGui::PopFont();
    ImGui::TextColored(ImColor(kText),
                       link.connected ? "Release the controls to drive" : "Waiting for the link");
  }
}

void drawStatus(SessionPhase phase, const SimSnapshot& snap, const HudLayout& layout,
                const SessionInfo& info) {
  const bool link = snap.link.settings.kind != LinkKind::Off;
  if (phase != SessionPhase::Paused && info.device.empty() && info.pause_control.empty() && !link)
    return;
  const float m = margin(layout);
  ImGui::SetNextWindowPos(ImVec2(float(layout.screen.w) - m, float(cameraRowBottom(layout)) + m),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  if (ImGui::Begin("##status", nullptr, kPanelFlags)) {
    if (phase == SessionPhase::Paused) {
      ImGui::PushFont(font(UiFont::Heading));
      ImGui::TextColored(ImColor(kWarning), "PAUSED");
      ImGui::PopFont();
      ImGui::SameLine();
    }
    ImGui::TextColored(ImColor(kDim), "%s", info.device.c_str());
    if (!info.pause_control.empty()) {
      ImGui::SameLine();
      ImGui::TextColored(ImColor(kDim), "  %s: menu", info.pause_control.c_str());
    }
    if (link) drawLinkStatus(snap);
  }
  ImGui::End();
}

}  // namespace rcvsim::ui
