#include "rcvsim/hud/editor_ui.h"

#include <algorithm>

#include "ui_style.h"

namespace rcvsim {

namespace {

using Kind = EditorAction::Kind;

constexpr ImGuiWindowFlags kSideFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                        ImGuiWindowFlags_NoSavedSettings |
                                        ImGuiWindowFlags_NoCollapse;
// the side panels' shares of the frame's width
constexpr float kSceneShare = 0.2f;
constexpr float kFormShare = 0.27f;

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

void fileMenu(const EditorView& view, EditorAction& action) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::BeginMenu("New from template")) {
    for (size_t i = 0; i < view.catalogue.templates.size(); ++i)
      if (ImGui::MenuItem(view.catalogue.templates[i].c_str())) action = {Kind::New, "", "", "", i};
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S")) action.kind = Kind::Save;
  ImGui::Separator();
  if (ImGui::MenuItem("Close the editor", "Ctrl+Q")) action.kind = Kind::Quit;
  ImGui::EndMenu();
}

void editMenu(const EditorView& view, EditorAction& action) {
  if (!ImGui::BeginMenu("Edit")) return;
  const std::string undo = "Undo " + view.undo, redo = "Redo " + view.redo;
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, !view.undo.empty())) action.kind = Kind::Undo;
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, !view.redo.empty())) action.kind = Kind::Redo;
  if (ImGui::MenuItem("Delete", "Del", false, view.selected != "-"))
    action.kind = Kind::RemoveSelected;
  ImGui::EndMenu();
}

// a submenu of kinds, each arming a placement of `what`
void placeMenu(const char* title, const char* what, const std::vector<std::string>& kinds,
               EditorAction& action) {
  if (!ImGui::BeginMenu(title)) return;
  for (const std::string& kind : kinds)
    if (ImGui::MenuItem(kind.c_str())) action = {Kind::Place, what, kind, "", 0};
  ImGui::EndMenu();
}

void objectiveMenu(const EditorView& view, EditorAction& action) {
  if (!ImGui::BeginMenu("Objective")) return;
  const EditorCatalogue& c = view.catalogue;
  for (const std::string& kind : c.objectives) {
    const bool zoned = contains(c.zoned, kind);
    const auto targets = std::find_if(view.targets.begin(), view.targets.end(),
                                      [&](const EditorTargets& t) { return t.kind == kind; });
    if (targets != view.targets.end()) {
      // the target first: the loader refuses the objective without it
      if (ImGui::BeginMenu(kind.c_str())) {
        for (const std::string& target : targets->props)
          if (ImGui::MenuItem(target.c_str()))
            action = {zoned ? Kind::Place : Kind::AddObjective, "objective", kind, target, 0};
        if (targets->props.empty()) ImGui::MenuItem(targets->none.c_str(), nullptr, false, false);
        ImGui::EndMenu();
      }
    } else if (ImGui::MenuItem(kind.c_str())) {
      action = {zoned ? Kind::Place : Kind::AddObjective, "objective", kind, "", 0};
    }
  }
  ImGui::EndMenu();
}

void addMenu(const EditorView& view, EditorAction& action) {
  if (!ImGui::BeginMenu("Add")) return;
  const EditorCatalogue& c = view.catalogue;
  placeMenu("Prop", "prop", c.props, action);
  placeMenu("Obstacle", "obstacle", c.obstacles, action);
  if (ImGui::MenuItem("Rubble")) action = {Kind::Place, "debris", "", "", 0};
  placeMenu("Surface", "surface", c.grounds, action);
  objectiveMenu(view, action);
  if (ImGui::BeginMenu("Criterion")) {
    for (const std::string& metric : c.metrics)
      if (ImGui::MenuItem(metric.c_str())) action = {Kind::AddCriterion, "", metric, "", 0};
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Link station")) action = {Kind::Place, "station", "", "", 0};
  ImGui::EndMenu();
}

void menuBar(const EditorView& view, EditorAction& action) {
  if (!ImGui::BeginMainMenuBar()) return;
  fileMenu(view, action);
  editMenu(view, action);
  addMenu(view, action);
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Top-down", "T", view.top_down)) action.kind = Kind::ToggleTopDown;
    char grid[48];
    std::snprintf(grid, sizeof grid, "Snap to a %.2g m grid", view.grid_m);
    if (ImGui::MenuItem(grid, "G", view.snap)) action.kind = Kind::ToggleSnap;
    if (ImGui::MenuItem("Set moved props on the ground", nullptr, view.snap_ground))
      action.kind = Kind::ToggleGround;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Test")) {
    if (ImGui::MenuItem("Test drive", "F5")) action.kind = Kind::TestDrive;
    if (ImGui::MenuItem("Record the expert run", nullptr, false, view.can_record_expert))
      action.kind = Kind::RecordExpert;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void entryList(const std::vector<EditorEntry>& entries, const EditorView& view,
               EditorAction& action) {
  for (const EditorEntry& e : entries) {
    ImGui::PushID(e.table.c_str());
    if (ImGui::Selectable(e.label.c_str(), e.table == view.selected))
      action = {Kind::Select, e.table, "", "", 0};
    ImGui::PopID();
  }
}

void scenePanel(const EditorView& view, float top, int width, int height, EditorAction& action) {
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kSceneShare * float(width), float(height) - top));
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Scene", nullptr, kSideFlags)) {
    ImGui::TextColored(ImColor(ui::kDim), "On the ground");
    entryList(view.entities, view, action);
    ImGui::Separator();
    ImGui::TextColored(ImColor(ui::kDim), "Settings, objectives, criteria");
    entryList(view.tables, view, action);
  }
  ImGui::End();
}

// what is being typed, with a caret; the whole value marked while typing replaces it
void typedText(const EditorView& view) {
  if (view.typed_whole && !view.typed.empty()) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::CalcTextSize(view.typed.c_str());
    ImGui::GetWindowDrawList()->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y),
                                              IM_COL32(60, 110, 180, 255));
  }
  const std::string typed = view.typed + "_";
  ImGui::TextColored(ImColor(ui::kWarning), "%s", typed.c_str());
}

// a field's value, or what is being typed into it with a caret
void fieldValue(const EditorView& view, const EditorField& field, EditorAction& action) {
  if (view.editing == field.key && view.typing_title.empty()) {
    typedText(view);
    return;
  }
  const std::string shown = field.value.empty() ? "(default)" : field.value;
  ImGui::PushID(field.key.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, field.value.empty() ? ui::kDim : ui::kText);
  if (ImGui::Selectable(shown.c_str())) action = {Kind::EditField, field.key, "", "", 0};
  ImGui::PopStyleColor();
  ImGui::PopID();
}

void formPanel(const EditorView& view, float top, int width, int height, EditorAction& action) {
  const float w = kFormShare * float(width);
  ImGui::SetNextWindowPos(ImVec2(float(width) - w, top));
  ImGui::SetNextWindowSize(ImVec2(w, float(height) - top));
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Properties", nullptr, kSideFlags)) {
    if (view.selected == "-") {
      ImGui::TextWrapped("Click something on the ground or in the scene's list.");
    } else {
      ImGui::Text("%s", view.selected.empty() ? "top level" : view.selected.c_str());
      ImGui::TextColored(ImColor(ui::kDim), "click a value, type, Enter; empty: the default");
      if (ImGui::BeginTable("fields", 2, ImGuiTableFlags_RowBg)) {
        for (const EditorField& field : view.fields) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(field.key.c_str());
          ImGui::TableNextColumn();
          fieldValue(view, field, action);
        }
        ImGui::EndTable();
      }
      if (ImGui::Button("Delete")) action.kind = Kind::RemoveSelected;
    }
    for (const std::string& error : view.errors)
      ImGui::TextColored(ImColor(ui::kDanger), "%s", error.c_str());
  }
  ImGui::End();
}

void statusLine(const EditorView& view, int width, int height) {
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const float h = ImGui::GetFrameHeight();
  const float y = float(height) - h;
  const float left = kSceneShare * float(width), right = (1 - kFormShare) * float(width);
  draw->AddRectFilled(ImVec2(left, y), ImVec2(right, float(height)), ui::kPanel);
  std::string text = view.file + (view.dirty ? " (not saved)" : "");
  if (!view.message.empty()) text += "   " + view.message;
  if (!view.drive.empty()) text += "   last test drive: " + view.drive;
  draw->AddText(ImVec2(left + 6, y + 0.5f * (h - ImGui::GetFontSize())), ui::kText, text.c_str());
}

// a typed name's prompt, in the middle of the view
void typingPrompt(const EditorView& view, int width, int height) {
  if (view.typing_title.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(0.5f * float(width), 0.4f * float(height)), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin("##prompt", nullptr, ui::kPanelFlags)) {
    ImGui::Text("%s", view.typing_title.c_str());
    typedText(view);
    ImGui::TextColored(ImColor(ui::kDim), "Enter to make it, Escape to leave it");
  }
  ImGui::End();
}

void outlines(const EditorView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (const EditorOutline& o : view.outlines) {
    if (o.points.size() < 6) continue;
    std::vector<ImVec2> ring;
    for (size_t i = 0; i + 1 < o.points.size(); i += 2)
      ring.emplace_back(o.points[i], o.points[i + 1]);
    const ImU32 c = ui::withAlpha(ui::colour(o.colour), o.selected ? 1.0f : 0.7f);
    draw->AddPolyline(ring.data(), int(ring.size()), c, ImDrawFlags_Closed,
                      o.selected ? 3.0f : 1.5f);
    if (!o.selected) continue;
    const float r = 0.5f * ImGui::GetFontSize();
    if (o.turn_x >= 0) draw->AddCircleFilled(ImVec2(o.turn_x, o.turn_y), r, ui::kWarning);
    if (o.scale_x >= 0)
      draw->AddRectFilled(ImVec2(o.scale_x - r, o.scale_y - r),
                          ImVec2(o.scale_x + r, o.scale_y + r), ui::kGood);
    // the label above the outline's topmost corner, where the handles are not
    const ImVec2 top = *std::min_element(
        ring.begin(), ring.end(), [](const ImVec2& a, const ImVec2& b) { return a.y < b.y; });
    const ImVec2 size = ImGui::CalcTextSize(o.label.c_str());
    draw->AddText(ImVec2(top.x - 0.5f * size.x, top.y - size.y - 1.5f * r), ui::kText,
                  o.label.c_str());
  }
}

}  // namespace

EditorUiResult drawEditorUi(const EditorView& view, int width, int height) {
  EditorUiResult result;
  outlines(view);
  menuBar(view, result.action);
  const float top = ImGui::GetFrameHeight();
  scenePanel(view, top, width, height, result.action);
  formPanel(view, top, width, height, result.action);
  statusLine(view, width, height);
  typingPrompt(view, width, height);
  // not IsAnyItemHovered: it holds the last frame's hover too, so a click that jumped from a
  // menu onto the view would be the menu's
  result.pointer_on_ui =
      ImGui::GetIO().WantCaptureMouse || ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow);
  return result;
}

}  // namespace rcvsim
