// The training layer's screens (briefing, pause menu, end screen, loading) and the frame that
// puts them over the driving panels.
#include "rcvsim/hud/training_ui.h"

#include <cstdio>

#include "ui_style.h"

namespace rcvsim {

namespace {

using ui::font;

bool beginScreen(const char* id, const HudLayout& layout, float width_share) {
  return ui::beginScreen(id, layout.screen.w, layout.screen.h, width_share);
}

using ui::heading;

const char* objectiveStateText(const ObjectiveSnapshot& o) {
  switch (o.state) {
    case ObjectiveState::Done:
      return o.limit ? "kept" : "done";
    case ObjectiveState::Failed:
      return "FAILED";
    case ObjectiveState::Current:
    case ObjectiveState::Pending:
      return o.limit ? "kept so far" : "not met";
  }
  return "";
}

void briefingObjectives(const SimSnapshot& snap) {
  heading("Objectives");
  for (const ObjectiveSnapshot& o : snap.objectives) {
    std::string line = (o.limit ? "Limit: " : "") + o.description;
    if (o.optional) line += "  (optional)";
    ImGui::Bullet();
    ImGui::TextWrapped("%s", line.c_str());
  }
  if (snap.time_limit > 0)
    ImGui::TextColored(ImColor(ui::kDim), "Time allowed: %s", formatClock(snap.time_limit).c_str());
}

void controlsTable(const SessionInfo& info) {
  char title[96];
  std::snprintf(title, sizeof title, "Controls (%s)", info.device.c_str());
  heading(title);
  if (!ImGui::BeginTable("##controls", 2, ImGuiTableFlags_SizingStretchProp)) return;
  for (const LegendRow& row : info.controls) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(ImColor(ui::kDim), "%s", row.action.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(row.controls.c_str());
  }
  ImGui::EndTable();
}

}  // namespace

TrainingUi::TrainingUi(SessionInfo info) : info_(std::move(info)) {}

void TrainingUi::reset() {
  messages_.clear();
  cursor_ = MenuCursor{};
  overlay_ = Overlay::None;
}

void TrainingUi::setDevice(std::string device, std::vector<LegendRow> controls) {
  info_.device = std::move(device);
  info_.controls = std::move(controls);
}

void TrainingUi::takeEvents(const std::vector<Event>& events, const SimSnapshot& snap) {
  for (const Event& e : events) {
    std::string text = eventMessage(e, info_, snap.objectives);
    if (text.empty()) continue;
    // an instructor's words are read, not glanced at
    const double seconds = e.kind() == EventKind::InstructorMessage ? 12.0 : 5.0;
    messages_.push_back(
        {std::move(text), e.time, eventKindInfo(e.kind()).tone == EventTone::Bad, seconds});
  }
  // the newest few; older ones have faded anyway
  constexpr size_t kKept = 3;
  if (messages_.size() > kKept)
    messages_.erase(messages_.begin(), messages_.end() - std::ptrdiff_t(kKept));
}

std::string tallyLine(const RunTally& t) {
  char line[160];
  std::snprintf(line, sizeof line, "Time %s    Distance %.1f m    Impacts %d    Resets %d",
                formatClock(t.time_s).c_str(), t.distance_m, t.impacts, t.resets);
  return line;
}

void TrainingUi::open(SessionPhase) {
  openOverlay(Overlay::None);
}

void TrainingUi::openOverlay(Overlay overlay) {
  overlay_ = overlay;
  cursor_ = MenuCursor{};
}

UiChoice TrainingUi::drawMenuButtons(const std::vector<Entry>& entries, const UiInput& input) {
  std::vector<std::string> labels;
  for (const Entry& e : entries) labels.push_back(e.second);
  const int chosen = ui::menuButtons(cursor_, labels, input);
  return chosen >= 0 ? entries[size_t(chosen)].first : UiChoice::None;
}

UiChoice TrainingUi::drawBriefing(const SimSnapshot& snap, const HudLayout& layout,
                                  const UiInput& input, bool from_pause) {
  UiChoice choice = UiChoice::None;
  if (beginScreen("##briefing", layout, 0.78f)) {
    ImGui::PushFont(font(UiFont::Banner));
    ImGui::TextUnformatted(info_.name.c_str());
    ImGui::PopFont();
    ImGui::Separator();
    if (ImGui::BeginTable("##briefing_columns", 2, ImGuiTableFlags_SizingStretchSame)) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", info_.description.c_str());
      ImGui::Spacing();
      briefingObjectives(snap);
      ImGui::TableNextColumn();
      controlsTable(info_);
      ImGui::EndTable();
    }
    ImGui::Separator();
    if (from_pause) {
      // back to the pause menu, which the trainee opened the briefing from
      if (drawMenuButtons({{UiChoice::Resume, "Back to the menu"}}, input) != UiChoice::None ||
          input.back)
        openOverlay(Overlay::None);
    } else {
      choice = drawMenuButtons({{UiChoice::Start, "Start  (" + info_.start_control + ")"},
                                {UiChoice::Quit, info_.quit_label}},
                               input);
    }
  }
  ImGui::End();
  return choice;
}

UiChoice TrainingUi::drawPauseMenu(const HudLayout& layout, const UiInput& input) {
  UiChoice choice = input.back ? UiChoice::Resume : UiChoice::None;
  if (beginScreen("##pause", layout, 0.3f)) {
    ImGui::PushFont(font(UiFont::Banner));
    ImGui::TextColored(ImColor(ui::kWarning), "PAUSED");
    ImGui::PopFont();
    std::vector<Entry> entries = {{UiChoice::Resume, "Resume  (" + info_.pause_control + ")"}};
    if (info_.can_restart) entries.push_back({UiChoice::Restart, "Restart the scenario"});
    entries.push_back({UiChoice::ResetVehicle, "Reset the vehicle"});
    entries.push_back({UiChoice::ShowBriefing, "The briefing"});
    entries.push_back({UiChoice::Quit, info_.quit_label});
    if (const UiChoice chosen = drawMenuButtons(entries, input); chosen != UiChoice::None)
      choice = chosen;
    ImGui::TextColored(ImColor(ui::kDim), "Reset: back where the vehicle last stood safely");
    if (!info_.station.empty()) ImGui::TextColored(ImColor(ui::kDim), "%s", info_.station.c_str());
  }
  ImGui::End();
  if (choice == UiChoice::ShowBriefing) {
    openOverlay(Overlay::Briefing);
    return UiChoice::None;
  }
  return choice;
}

UiChoice TrainingUi::drawEndScreen(const SimSnapshot& snap, const HudLayout& layout,
                                   const UiInput& input, const AttemptFigures& figures) {
  UiChoice choice = UiChoice::None;
  if (beginScreen("##end", layout, 0.5f)) {
    const RunState r = snap.run_state;
    const ImU32 colour = r == RunState::Success   ? ui::kGood
                         : r == RunState::TimeOut ? ui::kWarning
                                                  : ui::kDanger;
    const char* banner = r == RunState::Success   ? "SUCCESS"
                         : r == RunState::Failure ? "FAILED"
                         : r == RunState::TimeOut ? "TIME-OUT"
                         : r == RunState::Aborted ? "ABORTED"
                                                  : "STOPPED";
    ImGui::PushFont(font(UiFont::Banner));
    ImGui::TextColored(ImColor(colour), "%s", banner);
    if (figures.score) {
      ImGui::SameLine();
      ImGui::TextColored(ImColor(ui::kText), "   %.0f / 100", *figures.score);
    }
    ImGui::PopFont();
    ImGui::TextUnformatted(info_.name.c_str());
    ImGui::Separator();
    if (ImGui::BeginTable("##results", 2)) {
      // fixed widths: the table is the same size on its first frame, when the window is sized
      ImGui::TableSetupColumn("objective", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableSetupColumn("result", ImGuiTableColumnFlags_WidthFixed,
                              ImGui::CalcTextSize("kept so far at 00:00:00").x);
      for (const ObjectiveSnapshot& o : snap.objectives) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", o.description.c_str());
        ImGui::TableNextColumn();
        std::string state = objectiveStateText(o);
        if (o.settled_time >= 0 && !o.limit) state += " at " + formatClock(o.settled_time);
        ImGui::TextColored(ImColor(ui::stateColour(o.state)), "%s", state.c_str());
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted(tallyLine(figures.tally).c_str());
    if (!figures.standard.empty())
      ImGui::TextColored(ImColor(figures.passed ? ui::kGood : ui::kWarning), "%s",
                         figures.standard.c_str());
    if (!figures.report_folder.empty())
      ImGui::TextColored(ImColor(ui::kDim), "Report: %s", figures.report_folder.c_str());
    std::vector<Entry> entries;
    if (!figures.next_exercise.empty())
      entries.push_back({UiChoice::NextExercise, "Next exercise: " + figures.next_exercise});
    if (info_.can_restart) entries.push_back({UiChoice::Restart, "Restart the scenario"});
    if (info_.can_review) entries.push_back({UiChoice::Review, "Review this attempt"});
    if (info_.can_take_notes)
      entries.push_back({UiChoice::OpenNotes, figures.notes.empty() ? "Instructor's notes"
                                                                    : "Instructor's notes (kept)"});
    entries.push_back({UiChoice::Quit, info_.quit_label});
    choice = drawMenuButtons(entries, input);
    if (choice == UiChoice::OpenNotes) {
      openOverlay(Overlay::Notes);
      choice = UiChoice::None;
    }
  }
  ImGui::End();
  return choice;
}

// the instructor's notes on the attempt, typed in a box; Enter keeps them with the attempt
UiChoice TrainingUi::drawNotes(const HudLayout& layout, const UiInput& input,
                               const AttemptFigures& figures) {
  if (beginScreen("##notes", layout, 0.6f)) {
    heading("Instructor's notes");
    ImGui::TextWrapped(
        "What the trainee did well and what to work on: kept with this attempt in "
        "the records and its report.");
    const bool caret = std::fmod(ImGui::GetTime(), 1.0) < 0.6;
    ImGui::PushStyleColor(ImGuiCol_ChildBg, IM_COL32(30, 36, 42, 255));
    ImGui::BeginChild("##typed", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 5), true);
    ImGui::TextWrapped("%s%s", figures.typed_notes.c_str(), caret ? "_" : " ");
    ImGui::EndChild();
    ImGui::PopStyleColor();
    ImGui::TextColored(ImColor(ui::kDim), "Enter to keep them, Escape to leave them as they were");
  }
  ImGui::End();
  if (input.confirm || input.back) openOverlay(Overlay::None);
  return input.confirm ? UiChoice::SaveNotes : UiChoice::None;
}

UiChoice TrainingUi::drawConfirmQuit(const HudLayout& layout, const UiInput& input) {
  UiChoice choice = UiChoice::None;
  if (beginScreen("##confirm_quit", layout, 0.3f)) {
    heading(info_.quit_closes_app ? "Quit rcvsim?" : "Leave the exercise?", ui::kWarning);
    ImGui::TextWrapped("An attempt still running is kept as stopped, with its report.");
    // the first entry keeps the trainee in: one press more than they meant never quits
    const UiChoice chosen =
        drawMenuButtons({{UiChoice::Resume, "Back"}, {UiChoice::Quit, info_.quit_label}}, input);
    if (chosen == UiChoice::Quit) choice = UiChoice::Quit;
    if (chosen == UiChoice::Resume || input.back) openOverlay(Overlay::None);
  }
  ImGui::End();
  return choice;
}

void TrainingUi::drawDrivingPanels(SessionPhase phase, const SimSnapshot& snap,
                                   const HudLayout& layout) {
  ui::drawObjectivesPanel(snap, layout);
  ui::drawGuidancePanel(snap, layout);
  ui::drawMap(snap, layout);
  ui::drawTiltGauge(snap, layout, info_);
  ui::drawSpeedLimit(snap, layout);
  ui::drawPromptsAndMessages(snap, layout, info_, messages_);
  ui::drawStatus(phase, snap, layout, info_);
}

UiChoice TrainingUi::draw(SessionPhase phase, const SimSnapshot& snap, const HudLayout& layout,
                          const UiInput& input, const AttemptFigures& figures) {
  if (phase != SessionPhase::Briefing && phase != SessionPhase::Loading)
    drawDrivingPanels(phase, snap, layout);
  if (overlay_ == Overlay::ConfirmQuit) return drawConfirmQuit(layout, input);
  UiChoice choice = UiChoice::None;
  switch (phase) {
    case SessionPhase::Briefing:
      choice = drawBriefing(snap, layout, input, false);
      break;
    case SessionPhase::Paused:
      choice = overlay_ == Overlay::Briefing ? drawBriefing(snap, layout, input, true)
                                             : drawPauseMenu(layout, input);
      break;
    case SessionPhase::Ended:
      choice = overlay_ == Overlay::Notes ? drawNotes(layout, input, figures)
                                          : drawEndScreen(snap, layout, input, figures);
      break;
    case SessionPhase::Loading:
    case SessionPhase::Driving:
      break;
  }
  if (choice != UiChoice::Quit) return choice;
  // an ended attempt is kept already: going back to the launcher from it loses nothing
  if (phase == SessionPhase::Ended && !info_.quit_closes_app) return choice;
  openOverlay(Overlay::ConfirmQuit);
  return UiChoice::None;
}

void TrainingUi::drawLoading(const std::string& stage, double fraction, int width, int height) {
  const ImVec2 size{float(width), float(height)};
  ImGui::SetNextWindowPos(ImVec2(size.x / 2, size.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(0.5f * size.x, 0.0f));
  if (ImGui::Begin("##loading", nullptr, ui::kPanelFlags & ~ImGuiWindowFlags_AlwaysAutoResize)) {
    heading(info_.name.c_str());
    ImGui::Text("Building %s", stage.c_str());
    ImGui::ProgressBar(float(std::clamp(fraction, 0.0, 1.0)), ImVec2(-1, 0));
  }
  ImGui::End();
}

}  // namespace rcvsim
