#include "rcvsim/hud/launcher_ui.h"

#include <cstdio>

#include "ui_style.h"

namespace rcvsim {

namespace {

using Kind = LauncherAction::Kind;

LauncherAction act(Kind kind) {
  LauncherAction action;
  action.kind = kind;
  return action;
}

// the window sizes the settings offer, the default first
constexpr std::pair<int, int> kWindowSizes[] = {
    {1280, 720}, {1600, 900}, {1920, 1080}, {1024, 576}};

ImU32 stateColour(const std::string& state) {
  if (state == "passed") return ui::kGood;
  if (state == "open") return ui::kText;
  if (state == "closed") return ui::kDanger;
  return ui::kDim;
}

void title(const LauncherView& view) {
  ImGui::PushFont(ui::font(UiFont::Banner));
  ImGui::TextUnformatted("rcvsim");
  ImGui::PopFont();
  ImGui::TextColored(ImColor(ui::kDim), "MV-3 class remote-controlled vehicle: operator training");
  if (!view.trainee.empty())
    ImGui::TextColored(ImColor(ui::kText), "Signed in as %s", view.trainee.c_str());
  ImGui::TextColored(ImColor(ui::kDim), "Records: %s", view.records.c_str());
  if (!view.message.empty()) ImGui::TextColored(ImColor(ui::kDanger), "%s", view.message.c_str());
  ImGui::Separator();
}

void courseTable(const LauncherCourse& course, size_t index) {
  ui::heading(("Course: " + course.name).c_str());
  if (!course.description.empty()) ImGui::TextWrapped("%s", course.description.c_str());
  const std::string id = "##course" + std::to_string(index);
  if (!ImGui::BeginTable(id.c_str(), 4, ImGuiTableFlags_SizingStretchProp)) return;
  for (const LauncherExercise& e : course.exercises) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(ImColor(ui::kDim), "%s", e.module.c_str());
    ImGui::TableNextColumn();
    ImGui::TextColored(ImColor(e.state == "locked" ? ui::kDim : ui::kText), "%s", e.name.c_str());
    ImGui::TableNextColumn();
    ImGui::TextColored(ImColor(stateColour(e.state)), "%s", e.state.c_str());
    ImGui::TableNextColumn();
    ImGui::TextColored(ImColor(ui::kDim), "%s", e.detail.c_str());
  }
  ImGui::EndTable();
}

}  // namespace

void LauncherUi::open(Screen screen) {
  if (screen == Screen::ConfirmQuit && screen_ != Screen::ConfirmQuit) before_quit_ = screen_;
  screen_ = screen;
  cursor_ = MenuCursor{};
}

LauncherAction LauncherUi::draw(const LauncherView& view, const UiInput& input, int width,
                                int height) {
  LauncherAction action;
  if (ui::beginScreen("##launcher", width, height, screen_ == Screen::Home ? 0.8f : 0.5f)) {
    title(view);
    switch (screen_) {
      case Screen::SignIn:
        action = drawSignIn(view, input);
        break;
      case Screen::AddTrainee:
        action = drawAddTrainee(view, input);
        break;
      case Screen::Home:
        action = drawHome(view, input);
        break;
      case Screen::FreePractice:
        action = drawFreePractice(view, input);
        break;
      case Screen::EditScenario:
        action = drawEditScenario(view, input);
        break;
      case Screen::Settings:
        action = drawSettings(view, input);
        break;
      case Screen::ConfirmQuit:
        action = drawConfirmQuit(input);
        break;
    }
  }
  ImGui::End();
  return action;
}

LauncherAction LauncherUi::drawSignIn(const LauncherView& view, const UiInput& input) {
  ui::heading("Who is training?");
  if (view.roster.empty()) ImGui::TextWrapped("No trainee yet: add yourself to start the course.");
  std::vector<std::string> labels;
  // a new station has nobody on it: adding a trainee comes first
  if (view.roster.empty()) labels.push_back("Add a trainee");
  for (const std::string& name : view.roster) labels.push_back(name);
  if (!view.roster.empty()) labels.push_back("Add a trainee");
  labels.push_back("Edit a scenario (instructor)");
  labels.push_back("Quit");
  const int chosen = ui::menuButtons(cursor_, labels, input);
  if (chosen < 0) {
    if (input.back) open(Screen::ConfirmQuit);
    return {};
  }
  const std::string& label = labels[size_t(chosen)];
  if (size_t(chosen) == labels.size() - 1) {
    open(Screen::ConfirmQuit);
    return {};
  }
  if (size_t(chosen) == labels.size() - 2) {
    before_edit_ = Screen::SignIn;
    open(Screen::EditScenario);
    return {};
  }
  if (label == "Add a trainee" &&
      (view.roster.empty() ? chosen == 0 : size_t(chosen) == labels.size() - 3)) {
    open(Screen::AddTrainee);
    return {};
  }
  LauncherAction action;
  action.kind = Kind::SignIn;
  action.name = label;
  return action;
}

LauncherAction LauncherUi::drawAddTrainee(const LauncherView& view, const UiInput& input) {
  ui::heading("Add a trainee");
  ImGui::TextWrapped("Type the trainee's name as the instructor will read it in the records.");
  // the name as typed, in a box, with a caret that blinks
  const bool caret = std::fmod(ImGui::GetTime(), 1.0) < 0.6;
  ImGui::PushFont(ui::font(UiFont::Heading));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, IM_COL32(30, 36, 42, 255));
  ImGui::BeginChild("##name", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 1.6f), true);
  ImGui::Text("%s%s", view.typed.c_str(), caret ? "_" : " ");
  ImGui::EndChild();
  ImGui::PopStyleColor();
  ImGui::PopFont();
  ImGui::TextColored(ImColor(ui::kDim), "Enter to add and sign in, Escape to go back");
  if (input.back) {
    open(Screen::SignIn);
    return {};
  }
  if (!input.confirm) return {};
  LauncherAction action;
  action.kind = Kind::AddTrainee;
  action.name = view.typed;
  return action;
}

LauncherAction LauncherUi::drawHome(const LauncherView& view, const UiInput& input) {
  for (size_t i = 0; i < view.courses.size(); ++i) courseTable(view.courses[i], i);
  ImGui::Separator();
  // the next exercise first, then the others that may be tried, then the rest of the launcher
  struct Entry {
    LauncherAction action;
    std::string label;
  };
  std::vector<Entry> entries;
  bool next_named = false;
  for (size_t c = 0; c < view.courses.size(); ++c)
    for (const LauncherExercise& e : view.courses[c].exercises) {
      if (e.state != "open" && e.state != "passed") continue;
      Entry entry;
      entry.action.kind = Kind::StartExercise;
      entry.action.course = c;
      entry.action.exercise = e.id;
      if (e.state == "open" && !next_named) {
        entry.label = "Next exercise: " + e.name;
        next_named = true;
        entries.insert(entries.begin(), entry);
        continue;
      }
      entry.label = (e.state == "passed" ? "Again: " : "Exercise: ") + e.name;
      entries.push_back(entry);
    }
  const size_t exercises = entries.size();
  entries.push_back({act(Kind::None), "Free practice"});
  entries.push_back({act(Kind::None), "Settings"});
  entries.push_back({act(Kind::SignOut), "Sign out"});
  entries.push_back({act(Kind::None), "Quit"});
  std::vector<std::string> labels;
  for (const Entry& e : entries) labels.push_back(e.label);
  const int chosen = ui::menuButtons(cursor_, labels, input);
  if (chosen < 0) return {};
  const size_t i = size_t(chosen);
  if (i < exercises || entries[i].action.kind == Kind::SignOut) {
    if (entries[i].action.kind == Kind::SignOut) open(Screen::SignIn);
    return entries[i].action;
  }
  if (i == exercises) open(Screen::FreePractice);
  if (i == exercises + 1) {
    editing_ = view.settings;
    open(Screen::Settings);
  }
  if (i == entries.size() - 1) open(Screen::ConfirmQuit);
  return {};
}

LauncherAction LauncherUi::drawFreePractice(const LauncherView& view, const UiInput& input) {
  ui::heading("Free practice");
  ImGui::TextWrapped("Any scenario, scored and kept in the records, outside the course.");
  std::vector<std::string> labels;
  for (const LauncherScenario& s : view.scenarios) labels.push_back(s.name + "   (" + s.file + ")");
  labels.push_back("Back");
  const int chosen = ui::menuButtons(cursor_, labels, input);
  if (input.back || chosen == int(labels.size()) - 1) {
    open(Screen::Home);
    return {};
  }
  if (chosen < 0) return {};
  LauncherAction action;
  action.kind = Kind::StartScenario;
  action.scenario = size_t(chosen);
  return action;
}

LauncherAction LauncherUi::drawEditScenario(const LauncherView& view, const UiInput& input) {
  ui::heading("Edit a scenario");
  ImGui::TextWrapped(
      "Opens it in the scenario editor: place and shape what it holds, test-drive it (F5), "
      "save it (Ctrl+S). The same as rcvsim --edit FILE.");
  std::vector<std::string> labels;
  for (const LauncherScenario& s : view.scenarios) labels.push_back(s.name + "   (" + s.file + ")");
  labels.push_back("Back");
  const int chosen = ui::menuButtons(cursor_, labels, input);
  if (input.back || chosen == int(labels.size()) - 1) {
    open(before_edit_);
    return {};
  }
  if (chosen < 0) return {};
  LauncherAction action;
  action.kind = Kind::EditScenario;
  action.scenario = size_t(chosen);
  return action;
}

LauncherAction LauncherUi::drawSettings(const LauncherView& view, const UiInput& input) {
  ui::heading("Settings");
  char volume[48], window[64];
  std::snprintf(volume, sizeof volume, "Volume: %.0f %%", 100 * editing_.volume);
  std::snprintf(window, sizeof window, "Window: %d x %d (from the next start)", editing_.width,
                editing_.height);
  const std::vector<std::string> labels = {
      volume,
      std::string("Sound at the start: ") + (editing_.mute ? "off" : "on"),
      window,
      "Quality: " + editing_.quality + " (terrain detail, dust, the small views' reach)",
      "Save and go back",
      "Back without saving"};
  ImGui::TextColored(ImColor(ui::kDim), "Input bindings: %s", view.bindings.c_str());
  const int chosen = ui::menuButtons(cursor_, labels, input);
  if (input.back || chosen == 5) {
    open(Screen::Home);
    return {};
  }
  switch (chosen) {
    case 0:  // up in fifths, and round to silence
      editing_.volume = editing_.volume >= 0.99 ? 0.0 : std::min(1.0, editing_.volume + 0.2);
      break;
    case 1:
      editing_.mute = !editing_.mute;
      break;
    case 2: {
      size_t next = 0;
      for (size_t i = 0; i < std::size(kWindowSizes); ++i)
        if (kWindowSizes[i] == std::pair{editing_.width, editing_.height})
          next = (i + 1) % std::size(kWindowSizes);
      editing_.width = kWindowSizes[next].first;
      editing_.height = kWindowSizes[next].second;
      break;
    }
    case 3:  // down a step, and round to the top
      editing_.quality = editing_.quality == "high"     ? "medium"
                         : editing_.quality == "medium" ? "low"
                                                        : "high";
      break;
    case 4: {
      open(Screen::Home);
      LauncherAction action;
      action.kind = Kind::SaveSettings;
      action.settings = editing_;
      return action;
    }
    default:
      break;
  }
  return {};
}

LauncherAction LauncherUi::drawConfirmQuit(const UiInput& input) {
  ui::heading("Quit rcvsim?", ui::kWarning);
  // the first entry keeps the trainee in: one press more than they meant never quits
  const int chosen = ui::menuButtons(cursor_, {"Back", "Quit"}, input);
  if (chosen == 1) return act(Kind::Quit);
  if (chosen == 0 || input.back) open(before_quit_);
  return {};
}

}  // namespace rcvsim
