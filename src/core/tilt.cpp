#include "rcvsim/core/tilt.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

// Roll and pitch of the chassis' yaw-pitch-roll angles: pitch is the forward axis' angle above
// the horizon (-90..90), roll the turn about that axis that brings the up axis where it is
// (-180..180). Read from the up axis as well as the left one, a vehicle on its roof rolls 180
// degrees; asin of the left axis' height alone read it as level, and on its side as 90 either way.
Tilt tiltOf(const Pose& chassis, double tip_roll_deg, double tip_pitch_deg) {
  constexpr double kDegrees = 180.0 / M_PI;
  const Vec3 forward = chassis.orientation * Vec3::UnitX();
  const Vec3 left = chassis.orientation * Vec3::UnitY();
  const Vec3 up = chassis.orientation * Vec3::UnitZ();
  Tilt t;
  t.pitch_deg = std::asin(std::clamp(forward.z(), -1.0, 1.0)) * kDegrees;
  t.roll_deg = std::atan2(left.z(), up.z()) * kDegrees;  // left side up: right down
  t.risk = std::max(std::abs(t.roll_deg) / tip_roll_deg, std::abs(t.pitch_deg) / tip_pitch_deg);
  return t;
}

}  // namespace rcvsim
