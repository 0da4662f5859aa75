// How far the vehicle leans against the angles it tips over at: the HUD's gauge warns with it and
// the assessment measures with it, so the two always agree.
#pragma once

#include "rcvsim/core/math.h"

namespace rcvsim {

/// The vehicle's tilt against the angles it tips over at.
struct Tilt {
  double roll_deg = 0.0;   ///< right side down is + (-180..180: on its roof 180)
  double pitch_deg = 0.0;  ///< nose up is + (-90..90)
  double risk = 0.0;       ///< the larger of |roll| / tip roll and |pitch| / tip pitch
};

/// Tilt of `chassis` (x forward, z up) against the tip-over angles.
Tilt tiltOf(const Pose& chassis, double tip_roll_deg, double tip_pitch_deg);
/// The share of the tip-over angle from which the gauge warns.
inline constexpr double kTiltWarning = 0.6;
/// The share from which it warns loudly.
inline constexpr double kTiltDanger = 0.8;

}  // namespace rcvsim
