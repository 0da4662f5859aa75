#include "ui_style.h"

namespace rcvsim::ui {

bool beginScreen(const char* id, int width, int height, float width_share) {
  const ImVec2 size{float(width), float(height)};
  ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), size, IM_COL32(0, 0, 0, 110));
  ImGui::SetNextWindowPos(ImVec2(size.x / 2, size.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(width_share * size.x, 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(size.x, 0.92f * size.y));
  ImGui::SetNextWindowBgAlpha(0.88f);
  return ImGui::Begin(id, nullptr, kScreenFlags);
}

void heading(const char* text, ImU32 colour) {
  ImGui::PushFont(font(UiFont::Heading));
  ImGui::TextColored(ImColor(colour), "%s", text);
  ImGui::PopFont();
}

int menuButtons(MenuCursor& cursor, const std::vector<std::string>& labels, const UiInput& input) {
  int chosen = cursor.navigate(input, int(labels.size()));
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::PushFont(font(UiFont::Heading));
  for (size_t i = 0; i < labels.size(); ++i) {
    const bool selected = int(i) == cursor.selected;
    if (selected) {
      ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      ImGui::PushStyleVar(ImGuiStyleVar_FrameBorderSize, 2.0f);
    }
    ImGui::PushID(int(i));
    if (ImGui::Button(labels[i].c_str(), ImVec2(width, 0))) chosen = int(i);
    ImGui::PopID();
    if (ImGui::IsItemHovered() && ImGui::GetIO().MouseDelta.x != 0) cursor.selected = int(i);
    if (selected) {
      ImGui::PopStyleVar();
      ImGui::PopStyleColor();
    }
  }
  ImGui::PopFont();
  ImGui::TextColored(ImColor(kDim), "Up / Down to choose, Enter or (A) to confirm");
  return chosen;
}

}  // namespace rcvsim::ui
