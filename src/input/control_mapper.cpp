#include "rcvsim/input/control_mapper.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

namespace {

uint32_t momentaryBit(Action action) {
  switch (action) {
    case Action::NextCamera:
      return kButtonNextCamera;
    case Action::PrevCamera:
      return kButtonPrevCamera;
    case Action::Tow:
      return kButtonTow;
    case Action::Carry:
      return kButtonCarry;
    case Action::ToggleStats:
      return kButtonToggleStats;
    case Action::Mute:
      return kButtonMute;
    case Action::Pause:
      return kButtonPause;
    case Action::ResetVehicle:
      return kButtonResetVehicle;
    case Action::Quit:
      return kButtonQuit;
    default:
      return kButtonNone;
  }
}

bool isFullAxis(AnalogTarget target) {
  return target == AnalogTarget::Throttle || target == AnalogTarget::Steering;
}

}  // namespace

ControlMapper::ControlMapper(const InputSettings& settings)
    : settings_(settings), throttle_(settings.throttle), steering_(settings.steering) {}

void ControlMapper::press(Action action) {
  if (held_[index(action)]++ > 0) return;  // only the first source going down is an edge
  switch (action) {
    case Action::GearToggle:
      gear_ = gear_ == Gear::Normal ? Gear::Low : Gear::Normal;
      break;
    case Action::HandbrakeToggle:
      handbrake_ = !handbrake_;
      break;
    default:
      buttons_ |= momentaryBit(action);
      break;
  }
}

void ControlMapper::release(Action action) {
  int& count = held_[index(action)];
  if (count > 0) --count;
}

void ControlMapper::gamepadAxis(AnalogTarget target, float raw) {
  float value = applyDeadZone(raw, settings_.dead_zone);
  if (!isFullAxis(target)) value = std::max(value, 0.0f);
  // several controls on one target: the one pushed furthest wins
  float& slot = axes_[index(target)];
  if (std::abs(value) > std::abs(slot)) slot = value;
}

float ControlMapper::gamepadValue(AnalogTarget full, AnalogTarget positive,
                                  AnalogTarget negative) const {
  const float full_value = axes_[index(full)];
  const float half_value = axes_[index(positive)] - axes_[index(negative)];
  return std::abs(full_value) >= std::abs(half_value) ? full_value : half_value;
}

ControlFrame ControlMapper::frame(double dt) {
  const int throttle_dir = static_cast<int>(held(Action::ThrottleForward)) -
                           static_cast<int>(held(Action::ThrottleBack));
  const int steering_dir =
      static_cast<int>(held(Action::SteerRight)) - static_cast<int>(held(Action::SteerLeft));
  throttle_.advance(throttle_dir, dt);
  steering_.advance(steering_dir, dt);

  const float pad_throttle = gamepadValue(AnalogTarget::Throttle, AnalogTarget::ThrottleForward,
                                          AnalogTarget::ThrottleBack);
  const float pad_steering =
      gamepadValue(AnalogTarget::Steering, AnalogTarget::SteerRight, AnalogTarget::SteerLeft);

  ControlFrame out;
  out.throttle = pad_throttle != 0.0f ? pad_throttle : throttle_.value();
  out.steering = pad_steering != 0.0f ? pad_steering : steering_.value();
  out.gear = gear_;
  out.handbrake = handbrake_;
  out.buttons = buttons_;
  buttons_ = 0;
  axes_.fill(0.0f);
  framed_gear_ = gear_;
  framed_handbrake_ = handbrake_;
  return out;
}

void ControlMapper::dropPresses() {
  // going back to the last frame's toggles undoes any number of presses since, pairs included
  buttons_ = 0;
  gear_ = framed_gear_;
  handbrake_ = framed_handbrake_;
}

}  // namespace rcvsim
