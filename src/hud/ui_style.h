// Shared look of the training layer: fonts, colours and the window flags of its panels.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rcvsim/hud/objective_colours.h"
#include "rcvsim/hud/training_ui.h"

namespace rcvsim::ui {

/// The font of `which`, or ImGui's default when the layer loaded fewer.
inline ImFont* font(UiFont which) {
  ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  const int i = static_cast<int>(which);
  return i < atlas->Fonts.Size ? atlas->Fonts[i] : ImGui::GetFont();
}

/// ImGui's colour from the RGBA (red in the lowest byte) the HUD's constants use.
inline ImU32 colour(uint32_t rgba) {
  return ImU32(rgba);  // ImGui packs IM_COL32 the same way
}

/// A colour with its alpha replaced.
inline ImU32 withAlpha(ImU32 c, float alpha) {
  return (c & 0x00ffffffu) | (ImU32(std::clamp(alpha, 0.0f, 1.0f) * 255.0f) << 24);
}

/// The colour of an objective's state, as the world markers draw it.
ImU32 stateColour(ObjectiveState state, bool no_go = false);

inline constexpr ImU32 kText = IM_COL32(235, 238, 240, 255);
inline constexpr ImU32 kDim = IM_COL32(160, 168, 175, 255);
inline constexpr ImU32 kWarning = IM_COL32(255, 190, 40, 255);
inline constexpr ImU32 kDanger = kObjectiveFailedRgba;
inline constexpr ImU32 kGood = kObjectiveDoneRgba;
inline constexpr ImU32 kPanel = IM_COL32(12, 16, 20, 150);

/// A panel: no title, no moving, sized to its content, a translucent background.
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs;

/// A screen: a panel that takes the pointer.
inline constexpr ImGuiWindowFlags kScreenFlags =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoNav;

/// Begins a centred screen window `width_share` of a `width` x `height` frame wide over a
/// darkened frame; its height fits its content (end it with ImGui::End whatever it returns).
bool beginScreen(const char* id, int width, int height, float width_share);
/// A heading in the heading font.
void heading(const char* text, ImU32 colour = kText);
/// A menu of full-width buttons, the cursor's one marked, moved by the keyboard and gamepad
/// and by the pointer; returns the entry chosen this frame, or -1.
int menuButtons(MenuCursor& cursor, const std::vector<std::string>& labels, const UiInput& input);

/// The bottom of the HUD's top camera row (px), where panels start.
int cameraRowBottom(const HudLayout& layout);

/// Margin between panels and the frame's edges at this frame size (px).
inline float margin(const HudLayout& layout) {
  return std::max(4.0f, float(layout.screen.h) / 120.0f);
}

/// Side of the square map in the bottom right corner (px).
inline float mapSide(const HudLayout& layout) {
  return std::round(0.25f * float(layout.screen.h));
}

/// Draws the driving panels (see TrainingUi::draw).
void drawObjectivesPanel(const SimSnapshot& snap, const HudLayout& layout);
void drawGuidancePanel(const SimSnapshot& snap, const HudLayout& layout);
void drawMap(const SimSnapshot& snap, const HudLayout& layout);
void drawTiltGauge(const SimSnapshot& snap, const HudLayout& layout, const SessionInfo& info);
void drawSpeedLimit(const SimSnapshot& snap, const HudLayout& layout);
void drawPromptsAndMessages(const SimSnapshot& snap, const HudLayout& layout,
                            const SessionInfo& info,
                            const std::vector<TrainingUi::Message>& messages);
void drawStatus(SessionPhase phase, const SimSnapshot& snap, const HudLayout& layout,
                const SessionInfo& info);

}  // namespace rcvsim::ui
