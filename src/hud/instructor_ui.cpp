#include "rcvsim/hud/instructor_ui.h"

#include "ui_style.h"

namespace rcvsim {

namespace {

// an ImGui slider over a double setting
bool slider(const char* label, double& value, float lo, float hi, const char* format) {
  float v = float(value);
  const bool changed = ImGui::SliderFloat(label, &v, lo, hi, format);
  if (changed) value = double(v);
  return changed;
}

void drawState(const LinkSnapshot& link) {
  ImGui::Text("%s link, station %.0f m away", linkKindName(link.settings.kind), link.distance_m);
  if (!link.connected && link.margin_db > 0)
    ImGui::Text("dropped by a fault (the signal itself has %.1f dB of margin)", link.margin_db);
  else
    ImGui::Text("margin %.1f dB (shadowing %.1f dB), quality %.0f %%", link.margin_db,
                link.obstruction_db, 100 * link.quality);
  ImGui::Text("video %.0f kbit/s, loss %.1f %%, last command %.2f s ago", link.bandwidth_bps / 1000,
              100 * link.loss, link.command_age_s);
  if (!link.connected) ImGui::TextColored(ImColor(ui::kDanger), "LINK LOST");
  if (link.control_stopped) ImGui::TextColored(ImColor(ui::kDanger), "failsafe holds the vehicle");
}

}  // namespace

std::optional<LinkCommand> InstructorPanel::draw(const LinkSnapshot& link,
                                                 std::span<const std::string> cameras,
                                                 const HudLayout& layout) {
  if (!open_) return std::nullopt;
  if (!editing_) settings_ = link.settings;
  std::optional<LinkCommand> command;
  const float m = ui::margin(layout);
  // first in the middle of the left edge, clear of the objectives above it; the instructor may
  // move it or fold it to its title bar
  ImGui::SetNextWindowPos(ImVec2(m, 0.6f * float(layout.screen.h)), ImGuiCond_FirstUseEver,
                          ImVec2(0.0f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
  if (ImGui::Begin("Instructor: radio link (F2)", &open_, flags)) {
    drawState(link);
    ImGui::Separator();
    command = drawSettings();
    ImGui::Separator();
    if (std::optional<LinkCommand> fault = drawFaults(cameras)) command = fault;
  }
  ImGui::End();
  return command;
}

// settings: edited here, applied together
std::optional<LinkCommand> InstructorPanel::drawSettings() {
  int kind = int(settings_.kind);
  bool changed = ImGui::Combo("kind", &kind, "off\0digital\0analogue\0");
  settings_.kind = LinkKind(kind);
  changed |= slider("latency ms", settings_.latency_ms, 0, 1000, "%.0f");
  changed |= slider("jitter ms", settings_.jitter_ms, 0, 300, "%.0f");
  changed |= slider("frame rate", settings_.frame_rate, 1, 60, "%.0f");
  double kbps = settings_.bandwidth_bps / 1000;
  changed |= slider("bandwidth kbit/s", kbps, 16, 20000, "%.0f");
  settings_.bandwidth_bps = kbps * 1000;
  changed |= slider("loss", settings_.loss, 0, 0.9f, "%.2f");
  changed |= slider("range m", settings_.range_m, 10, 5000, "%.0f");
  changed |= slider("control timeout s", settings_.control_timeout_s, 0.05f, 3, "%.2f");
  changed |= ImGui::Checkbox("single feed", &settings_.single_feed);
  if (changed) {
    editing_ = true;
    problem_ = linkSettingsProblem(settings_);
  }
  if (!editing_) return std::nullopt;
  std::optional<LinkCommand> command;
  if (!problem_.empty()) ImGui::TextColored(ImColor(ui::kWarning), "%s", problem_.c_str());
  ImGui::BeginDisabled(!problem_.empty());
  if (ImGui::Button("Apply")) {
    command = LinkCommand{settings_, std::nullopt};
    editing_ = false;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Discard")) editing_ = false;
  return command;
}

// faults start now and last the chosen time
std::optional<LinkCommand> InstructorPanel::drawFaults(std::span<const std::string> cameras) {
  ImGui::SliderFloat("fault seconds", &fault_seconds_, 1, 60, "%.0f");
  LinkFault fault;
  fault.duration_s = fault_seconds_;
  bool given = false;
  if (ImGui::Button("Drop the link")) {
    fault.kind = LinkFaultKind::Dropout;
    given = true;
  }
  if (!cameras.empty()) {
    camera_ = std::clamp(camera_, 0, int(cameras.size()) - 1);
    ImGui::SetNextItemWidth(120);
    if (ImGui::BeginCombo("##camera", cameras[size_t(camera_)].c_str())) {
      for (int i = 0; i < int(cameras.size()); ++i)
        if (ImGui::Selectable(cameras[size_t(i)].c_str(), i == camera_)) camera_ = i;
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Fail camera")) {
      fault.kind = LinkFaultKind::CameraFail;
      fault.camera = camera_;
      given = true;
    }
  }
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("##kbps", &fault_kbps_, 16, 2000, "%.0f kbit/s");
  ImGui::SameLine();
  if (ImGui::Button("Cut bandwidth")) {
    fault.kind = LinkFaultKind::Bandwidth;
    fault.bandwidth_bps = double(fault_kbps_) * 1000;
    given = true;
  }
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("##storm", &storm_level_, 0.1f, 1, "thickness %.1f");
  ImGui::SameLine();
  if (ImGui::Button("Dust storm")) {
    fault.kind = LinkFaultKind::DustStorm;
    fault.level = storm_level_;
    given = true;
  }
  if (!given) return std::nullopt;
  return LinkCommand{std::nullopt, fault};
}

}  // namespace rcvsim
