// The instructor's panel in the window: the radio link as it stands, its settings to change, and
// faults to trigger now. Drawn with Dear ImGui (a current context is needed); what it returns
// is applied by the session at the next step and recorded, so a replay does the same.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/link.h"
#include "rcvsim/hud/hud.h"

namespace rcvsim {

/// The instructor's panel and what is being edited in it.
class InstructorPanel {
 public:
  /// Shows or hides the panel (F2 in the window).
  void toggle() { open_ = !open_; }
  /// True while the panel is shown.
  bool open() const { return open_; }
  /// Draws the panel over the HUD; returns the command given this frame, if any.
  std::optional<LinkCommand> draw(const LinkSnapshot& link, std::span<const std::string> cameras,
                                  const HudLayout& layout);

 private:
  std::optional<LinkCommand> drawSettings();
  std::optional<LinkCommand> drawFaults(std::span<const std::string> cameras);

  bool open_ = false;
  bool editing_ = false;  // the settings below differ from the link's
  LinkSettings settings_;
  std::string problem_;  // why the settings cannot be applied
  int camera_ = 0;
  float fault_seconds_ = 5.0f;
  float fault_kbps_ = 128.0f;
  float storm_level_ = 0.7f;
};

}  // namespace rcvsim
