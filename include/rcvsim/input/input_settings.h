// What the operator can do, and the tuning of how keys and sticks become commands.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rcvsim/input/ramp.h"

namespace rcvsim {

/// Everything a key or gamepad button can be bound to.
enum class Action : uint8_t {
  ThrottleForward,  ///< ramps throttle towards +1 while held
  ThrottleBack,     ///< ramps throttle towards -1 while held
  SteerLeft,        ///< ramps steering towards -1 while held
  SteerRight,       ///< ramps steering towards +1 while held
  GearToggle,       ///< switches between Gear::Normal and Gear::Low on each press
  HandbrakeToggle,  ///< sets or releases the handbrake on each press
  NextCamera,       ///< momentary kButtonNextCamera
  PrevCamera,       ///< momentary kButtonPrevCamera
  Tow,              ///< momentary kButtonTow
  Carry,            ///< momentary kButtonCarry
  ToggleStats,      ///< momentary kButtonToggleStats
  Mute,             ///< momentary kButtonMute
  Pause,            ///< momentary kButtonPause: pause the session and open its menu
  ResetVehicle,     ///< momentary kButtonResetVehicle: back to the last safe pose
  Quit,             ///< momentary kButtonQuit
};
/// Number of Action values, for arrays indexed by action.
inline constexpr std::size_t kActionCount = 15;
static_assert(static_cast<std::size_t>(Action::Quit) + 1 == kActionCount);

/// Where a gamepad axis goes. Full axes (sticks) give -1..1; half axes (triggers, or one side of
/// a stick) only push one way and are combined as forward minus back.
enum class AnalogTarget : uint8_t {
  Throttle,         ///< full axis, + is forward
  Steering,         ///< full axis, + is right
  ThrottleForward,  ///< half axis pushing throttle forward
  ThrottleBack,     ///< half axis pushing throttle back
  SteerLeft,        ///< half axis pushing steering left
  SteerRight,       ///< half axis pushing steering right
};
/// Number of AnalogTarget values, for arrays indexed by target.
inline constexpr std::size_t kAnalogTargetCount = 6;
static_assert(static_cast<std::size_t>(AnalogTarget::SteerRight) + 1 == kAnalogTargetCount);

/// Position of an action in arrays indexed by action.
inline constexpr std::size_t index(Action action) {
  return static_cast<std::size_t>(action);
}
/// Position of a target in arrays indexed by target.
inline constexpr std::size_t index(AnalogTarget target) {
  return static_cast<std::size_t>(target);
}

/// The name used in bindings files, e.g. "throttle_forward".
std::string_view actionName(Action action);
/// The name used in bindings files under [gamepad.axes], e.g. "steering".
std::string_view analogTargetName(AnalogTarget target);
/// What the action does, for the operator's briefing screen, e.g. "Tow rope".
std::string_view actionLabel(Action action);

/// Tuning of the keyboard ramps and the gamepads.
struct InputSettings {
  RampTimes throttle{1.0, 0.5};  ///< keyboard throttle ramp (Chrono's keyboard driver: 1.0 s)
  RampTimes steering{0.5, 0.3};  ///< keyboard steering ramp (Chrono's keyboard driver: 0.5 s)
  float dead_zone = 0.15f;       ///< gamepad axis magnitude below which the axis reads zero
  bool rumble = true;            ///< whether ControlInput::rumble shakes the gamepads

  bool operator==(const InputSettings&) const = default;
};

}  // namespace rcvsim
