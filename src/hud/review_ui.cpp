// The review's control strip along the bottom of the frame, and the figures at the cursor.
#include "rcvsim/hud/review_ui.h"

#include <algorithm>
#include <cstdio>

#include "ui_style.h"

namespace rcvsim {

namespace {

using Kind = ReviewCommand::Kind;

// the time bar: a slider with a tick per event; a drag or a click on it seeks
ReviewCommand timeBar(const ReviewState& s, float width) {
  ReviewCommand command;
  float t = float(s.time);
  ImGui::SetNextItemWidth(width);
  const std::string label = formatClock(s.time) + " / " + formatClock(s.duration);
  if (ImGui::SliderFloat("##time", &t, 0.0f, float(std::max(s.duration, 1e-3)), label.c_str()))
    command = {Kind::Seek, double(t)};
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImDrawList* list = ImGui::GetWindowDrawList();
  for (const ReviewMark& m : s.marks) {
    const float x = a.x + (b.x - a.x) * float(m.time / std::max(s.duration, 1e-3));
    list->AddLine({x, a.y}, {x, a.y + 5}, m.bad ? ui::kDanger : ui::kWarning, 2.0f);
    list->AddLine({x, b.y - 5}, {x, b.y}, m.bad ? ui::kDanger : ui::kWarning, 2.0f);
  }
  return command;
}

// the row of buttons, and the keys that do the same
ReviewCommand buttons(const ReviewState& s) {
  ReviewCommand command;
  const struct {
    const char* label;
    Kind kind;
  } row[] = {{"|<", Kind::PreviousEvent},
             {"<", Kind::StepBack},
             {s.playing ? "Pause" : "Play", Kind::TogglePlay},
             {">", Kind::StepForward},
             {">|", Kind::NextEvent},
             {"-", Kind::Slower},
             {"+", Kind::Faster},
             {"camera", Kind::NextView},
             {"free", Kind::FreeCamera},
             {"quit", Kind::Quit}};
  for (size_t i = 0; i < std::size(row); ++i) {
    if (i > 0) ImGui::SameLine();
    if (ImGui::Button(row[i].label)) command.kind = row[i].kind;
    if (row[i].kind == Kind::Faster) {
      ImGui::SameLine();
      ImGui::TextColored(ImColor(ui::kWarning), "x%g", s.speed);
    }
  }
  ImGui::TextColored(
      ImColor(ui::kDim),
      "Space play   , . step   [ ] events   - + speed   C camera   F free   Esc quit");
  return command;
}

// the figures at the cursor and the nearest event before it
void readout(const ReviewState& s) {
  const ReviewReadout& r = s.readout;
  ImGui::Text(
      "%s   %.1f km/h   throttle %+.2f   steering %+.2f   roll %+.1f\xc2\xb0   pitch "
      "%+.1f\xc2\xb0",
      s.view.c_str(), displayedKmh(r.speed_mps), r.throttle, r.steering, r.roll_deg, r.pitch_deg);
  ImGui::Text("distance %.1f m   collisions %d", r.distance_m, r.impacts);
  const ReviewMark* last = nullptr;
  for (const ReviewMark& m : s.marks)
    if (m.time <= s.time + 1e-6) last = &m;
  if (last)
    ImGui::TextColored(ImColor(last->bad ? ui::kDanger : ui::kDim), "last event %s: %s",
                       formatClock(last->time).c_str(), last->text.c_str());
  else
    ImGui::TextColored(ImColor(ui::kDim), "no event yet");
}

}  // namespace

const std::vector<double>& reviewSpeeds() {
  static const std::vector<double> speeds = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
  return speeds;
}

double neighbourMark(const std::vector<ReviewMark>& marks, double time, bool forward) {
  // a little past the cursor, so that a jump from a mark goes on to the next one
  constexpr double kAway = 1e-3;
  if (forward) {
    for (const ReviewMark& m : marks)
      if (m.time > time + kAway) return m.time;
    return time;
  }
  for (auto m = marks.rbegin(); m != marks.rend(); ++m)
    if (m->time < time - kAway) return m->time;
  return time;
}

ReviewCommand drawReviewControls(const ReviewState& s, const HudLayout& layout) {
  // between the small windows and the map along the bottom, above the readout panel, so the
  // HUD stays as the trainee saw it
  const float m = ui::margin(layout);
  float left = m;
  for (const Rect& r : layout.slots)
    if (!r.empty() && r.y > layout.screen.h / 2 && r.x < layout.screen.w / 2)
      left = std::max(left, float(r.x + r.w) + m);
  const float right = float(layout.screen.w) - ui::mapSide(layout) - 2 * m;
  ImGui::SetNextWindowPos(ImVec2(left, float(layout.screen.h - readoutPanelHeight(layout)) - m),
                          ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(std::max(right - left, 0.4f * float(layout.screen.w)), 0));
  ImGui::SetNextWindowBgAlpha(0.78f);
  ReviewCommand command;
  if (ImGui::Begin("##review", nullptr, ui::kScreenFlags)) {
    ImGui::TextColored(ImColor(ui::kWarning), "REVIEW");
    ImGui::SameLine();
    ImGui::TextUnformatted(s.title.c_str());
    if (!s.notes.empty()) ImGui::TextWrapped("Instructor's notes: %s", s.notes.c_str());
    const ReviewCommand seek = timeBar(s, ImGui::GetContentRegionAvail().x);
    const ReviewCommand pressed = buttons(s);
    readout(s);
    command = seek.kind != Kind::None ? seek : pressed;
  }
  ImGui::End();
  return command;
}

}  // namespace rcvsim
