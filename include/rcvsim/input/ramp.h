// Keyboard keys are on or off; the vehicle wants analog commands. A Ramp turns a held key into
// a value that changes linearly through time, as in the reference paper's keyboard driver.
#pragma once

namespace rcvsim {

/// How long a ramp takes, in seconds; zero means an instant jump.
struct RampTimes {
  double rise_s = 1.0;  ///< time from 0 to full (±1) while a key is held
  double fall_s = 0.5;  ///< time from full back to 0 once it is released

  bool operator==(const RampTimes&) const = default;
};

/// A value in -1..1 driven by a direction of -1, 0 or +1 through time.
class Ramp {
 public:
  /// A ramp at rest (value 0) with the given rise and fall times.
  explicit Ramp(RampTimes times) : times_(times) {}

  /// Moves towards `direction` (sign only: -1, 0, +1) for dt seconds and returns the new value.
  /// Towards the opposite sign it first falls to zero, then rises with the time left in the step.
  float advance(int direction, double dt);
  /// The current value, -1..1.
  float value() const { return static_cast<float>(value_); }

 private:
  RampTimes times_;
  double value_ = 0.0;  // double so that N steps of rise/N add up to exactly full
};

/// Maps a raw axis value (-1..1) to 0 inside the dead zone and rescales the rest so that just
/// outside the dead zone is near 0 and full deflection is exactly ±1.
float applyDeadZone(float raw, float dead_zone);

}  // namespace rcvsim
