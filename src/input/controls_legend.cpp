#include "rcvsim/input/controls_legend.h"

#include <SDL_keyboard.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>

namespace rcvsim {

namespace {

// as printed on an Xbox-layout pad, in SDL_GameControllerButton order
constexpr std::array<std::string_view, SDL_CONTROLLER_BUTTON_MAX> kButtonLabels = {
    "A",
    "B",
    "X",
    "Y",
    "Back",
    "Guide",
    "Start",
    "Left stick click",
    "Right stick click",
    "Left shoulder",
    "Right shoulder",
    "D-pad up",
    "D-pad down",
    "D-pad left",
    "D-pad right",
    "Misc",
    "Paddle 1",
    "Paddle 2",
    "Paddle 3",
    "Paddle 4",
    "Touchpad",
};
// a button added by a newer SDL would get an empty label
static_assert(!kButtonLabels.back().empty());

// The control that moves `axis` towards `raw_sign`, e.g. "Left stick up"; empty for the negative
// side of a trigger, which only reads 0..1.
std::string_view axisLabel(SDL_GameControllerAxis axis, int raw_sign) {
  const bool positive = raw_sign > 0;
  switch (axis) {
    case SDL_CONTROLLER_AXIS_LEFTX:
      return positive ? "Left stick right" : "Left stick left";
    case SDL_CONTROLLER_AXIS_LEFTY:  // SDL reads stick up as negative
      return positive ? "Left stick down" : "Left stick up";
    case SDL_CONTROLLER_AXIS_RIGHTX:
      return positive ? "Right stick right" : "Right stick left";
    case SDL_CONTROLLER_AXIS_RIGHTY:
      return positive ? "Right stick down" : "Right stick up";
    case SDL_CONTROLLER_AXIS_TRIGGERLEFT:
      return positive ? "Left trigger" : "";
    case SDL_CONTROLLER_AXIS_TRIGGERRIGHT:
      return positive ? "Right trigger" : "";
    default:
      return "";
  }
}

// The action a target's positive reading stands for, and its negative one for a full axis.
std::pair<Action, std::optional<Action>> actionsOf(AnalogTarget target) {
  switch (target) {
    case AnalogTarget::Throttle:
      return {Action::ThrottleForward, Action::ThrottleBack};
    case AnalogTarget::Steering:
      return {Action::SteerRight, Action::SteerLeft};
    case AnalogTarget::ThrottleForward:
      return {Action::ThrottleForward, std::nullopt};
    case AnalogTarget::ThrottleBack:
      return {Action::ThrottleBack, std::nullopt};
    case AnalogTarget::SteerLeft:
      return {Action::SteerLeft, std::nullopt};
    case AnalogTarget::SteerRight:
      return {Action::SteerRight, std::nullopt};
  }
  return {Action::ThrottleForward, std::nullopt};  // unreachable: every target is listed
}

using ControlLabels = std::array<std::vector<std::string>, kActionCount>;

void add(ControlLabels& labels, Action action, std::string_view label) {
  std::vector<std::string>& list = labels[index(action)];
  if (!label.empty() && std::find(list.begin(), list.end(), label) == list.end()) {
    list.emplace_back(label);
  }
}

ControlLabels keyboardLabels(const Bindings& bindings) {
  ControlLabels labels;
  for (std::size_t i = 0; i < kActionCount; ++i) {
    for (SDL_Scancode key : bindings.keys[i]) add(labels, static_cast<Action>(i), keyLabel(key));
  }
  return labels;
}

ControlLabels gamepadLabels(const Bindings& bindings) {
  ControlLabels labels;
  for (std::size_t i = 0; i < kActionCount; ++i) {
    for (SDL_GameControllerButton button : bindings.buttons[i]) {
      add(labels, static_cast<Action>(i), kButtonLabels[static_cast<std::size_t>(button)]);
    }
  }
  for (std::size_t t = 0; t < kAnalogTargetCount; ++t) {
    const auto [positive, negative] = actionsOf(static_cast<AnalogTarget>(t));
    for (const AxisBinding& binding : bindings.axes[t]) {
      const int sign = binding.inverted ? -1 : 1;  // raw direction that reads positive
      add(labels, positive, axisLabel(binding.axis, sign));
      if (negative) add(labels, *negative, axisLabel(binding.axis, -sign));
    }
  }
  return labels;
}

}  // namespace

std::string keyLabel(SDL_Scancode code) {
  const std::string layout_name = SDL_GetKeyName(SDL_GetKeyFromScancode(code));
  return layout_name.empty() ? SDL_GetScancodeName(code) : layout_name;
}

std::vector<std::pair<std::string, std::string>> controlsLegend(const InputConfig& config,
                                                                ControlDevice device) {
  const ControlLabels labels = device == ControlDevice::Keyboard ? keyboardLabels(config.bindings)
                                                                 : gamepadLabels(config.bindings);
  std::vector<std::pair<std::string, std::string>> legend;
  for (std::size_t i = 0; i < kActionCount; ++i) {
    if (labels[i].empty()) continue;
    std::string controls;
    for (const std::string& label : labels[i]) controls += (controls.empty() ? "" : " / ") + label;
    legend.emplace_back(actionLabel(static_cast<Action>(i)), std::move(controls));
  }
  return legend;
}

}  // namespace rcvsim
