// The SDL-free half of the input: actions and axis readings in, control frames out. Kept apart
// from ControlInput so that ramps, dead zone, toggles and edges are testable without a device.
#pragma once

#include <array>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/input/input_settings.h"
#include "rcvsim/input/ramp.h"

namespace rcvsim {

/// Turns presses, releases and gamepad axis readings into one ControlFrame per step.
class ControlMapper {
 public:
  /// A mapper at rest: nothing held, Gear::Normal, handbrake off.
  explicit ControlMapper(const InputSettings& settings = {});

  /// A source bound to `action` went down. Sources are counted, so with W and Up both on
  /// throttle_forward, releasing one of them keeps the throttle held.
  void press(Action action);
  /// A source bound to `action` went up; unmatched releases are ignored.
  void release(Action action);
  /// Feeds one raw gamepad axis reading (-1..1, triggers 0..1) for the next frame only.
  void gamepadAxis(AnalogTarget target, float raw);

  /// Advances the keyboard ramps by dt seconds and returns the frame. A gamepad axis outside the
  /// dead zone overrides the ramp; momentary buttons and axis readings are cleared afterwards.
  ControlFrame frame(double dt);
  /// Forgets the momentary buttons and toggles (gear, handbrake) pressed since the last frame(),
  /// leaving what is held as it is: a key pressed to leave a menu must not tow or shift gear when
  /// driving resumes, but a throttle key still held keeps ramping.
  void dropPresses();

 private:
  bool held(Action action) const { return held_[static_cast<std::size_t>(action)] > 0; }
  // Larger-magnitude of the full axes and (forward half - back half), so a stick and a pair of
  // triggers bound to the same command do not add up.
  float gamepadValue(AnalogTarget full, AnalogTarget positive, AnalogTarget negative) const;

  InputSettings settings_;
  Ramp throttle_;
  Ramp steering_;
  std::array<int, kActionCount> held_{};
  std::array<float, kAnalogTargetCount> axes_{};  // strongest reading per target this frame
  uint32_t buttons_ = 0;                          // momentary bits since the last frame
  Gear gear_ = Gear::Normal;
  bool handbrake_ = false;
  Gear framed_gear_ = Gear::Normal;  // gear_ and handbrake_ as the last frame() returned them,
  bool framed_handbrake_ = false;    // what dropPresses() goes back to
};

}  // namespace rcvsim
