#include "rcvsim/core/tilt.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

Tilt tiltOf(const Pose& chassis, double tip_roll_deg, double tip_pitch_deg) {
  constexpr double kDegrees = 180.0 / M_PI;
  const Vec3 forward = chassis.orientation * Vec3::UnitX();
  const Vec3 left = chassis.orientation * Vec3::UnitY();
  Tilt t;
  t.pitch_deg = std::asin(std::clamp(forward.z(), -1.0, 1.0)) * kDegrees;
  t.roll_deg = std::asin(std::clamp(left.z(), -1.0, 1.0)) * kDegrees;  // left side up: right down
  t.risk = std::max(std::abs(t.roll_deg) / tip_roll_deg, std::abs(t.pitch_deg) / tip_pitch_deg);
  return t;
}

}  // namespace rcvsim
