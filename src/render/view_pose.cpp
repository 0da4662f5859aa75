#include "rcvsim/render/view_pose.h"

namespace rcvsim {

namespace {

// each vehicle camera sits in a housing about 0.2 m across; the near plane clears it
constexpr double kMountNearPlane = 0.25;
// the free views look at the middle of the vehicle, this high above its contact line (m)
constexpr double kLookAtHeight = 0.8;
constexpr double kThirdPersonFov = 60.0, kOperatorFov = 45.0;

}  // namespace

Quat ViewPose::orientation() const {
  const Vec3 x = forward.normalized();
  const Vec3 y = up.cross(x).normalized();
  Eigen::Matrix3d frame;
  frame << x, y, x.cross(y);
  return Quat(frame);
}

ViewPose viewPose(int view, const Pose& chassis, const std::vector<CameraMount>& mounts,
                  const ViewRig& rig, double operator_ground) {
  ViewPose pose;
  if (view >= 0 && view < int(mounts.size())) {
    const CameraMount& m = mounts[size_t(view)];
    // yaw + is to the right (a negative turn about z), pitch + looks up (negative about y)
    const Quat q = chassis.orientation *
                   Quat(Eigen::AngleAxisd(-m.yaw_deg * M_PI / 180.0, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(-m.pitch_deg * M_PI / 180.0, Vec3::UnitY()));
    pose.eye = chassis.transformPoint(m.position);
    pose.forward = q * Vec3::UnitX();
    pose.up = q * Vec3::UnitZ();
    pose.fov_deg = m.fov_deg;
    pose.near_plane = kMountNearPlane;
    return pose;
  }
  const bool third_person = view == int(mounts.size());
  const Vec3 target = chassis.position + Vec3(0, 0, kLookAtHeight);
  pose.eye = third_person ? chassis.position + yawRotation(chassis.yaw()) * rig.third_person_offset
                          : Vec3(rig.operator_position.x(), rig.operator_position.y(),
                                 operator_ground + rig.operator_eye_height);
  pose.forward = (target - pose.eye).normalized();
  pose.fov_deg = third_person ? kThirdPersonFov : kOperatorFov;
  return pose;
}

}  // namespace rcvsim
