// Math types shared by every module: Eigen in double precision, z up, x forward.
#pragma once

#include <Eigen/Geometry>

namespace rcvsim {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// A rigid transform: position in metres, orientation as a unit quaternion.
struct Pose {
  Vec3 position = Vec3::Zero();         ///< world position (m)
  Quat orientation = Quat::Identity();  ///< world orientation

  /// Maps a point from this pose's local frame to the world.
  Vec3 transformPoint(const Vec3& local) const { return position + orientation * local; }
  /// Heading angle about world z (rad), from the local x axis.
  double yaw() const {
    const Vec3 fwd = orientation * Vec3::UnitX();
    return std::atan2(fwd.y(), fwd.x());
  }
};

/// Quaternion for a rotation of `yaw` radians about world z.
inline Quat yawRotation(double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
}

/// Wraps an angle into (-pi, pi].
inline double wrapAngle(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

}  // namespace rcvsim
