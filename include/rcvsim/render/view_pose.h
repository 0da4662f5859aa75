// Where each view looks from: the one camera function the renderer draws with and the sound's
// listener follows. Plain math, no graphics.
#pragma once

#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {

/// Where the views that do not ride on the vehicle stand.
struct ViewRig {
  Vec3 third_person_offset{-9.0, 0.0, 4.5};  ///< third-person eye in the vehicle's heading frame
  Vec3 operator_position{-9.0, 7.0, 0.0};    ///< where the operator stands (z: on the ground)
  double operator_eye_height = 1.65;         ///< the operator's eyes above the ground (m)
};

/// A view's camera.
struct ViewPose {
  Vec3 eye = Vec3::Zero();       ///< camera position (world)
  Vec3 forward = Vec3::UnitX();  ///< viewing direction (unit)
  Vec3 up = Vec3::UnitZ();       ///< up on screen (unit, or near it)
  double fov_deg = 60.0;         ///< vertical field of view
  double near_plane = 0.1;       ///< nearest distance drawn (m)

  /// The camera frame as a rotation: x forward, z up (y to the left).
  Quat orientation() const;
};

/// The pose of `view` (numbered as in hud.h: mounts, third person, operator) for a chassis
/// pose; `operator_ground` is the terrain height under the operator.
ViewPose viewPose(int view, const Pose& chassis, const std::vector<CameraMount>& mounts,
                  const ViewRig& rig, double operator_ground);

}  // namespace rcvsim
