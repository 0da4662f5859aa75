#include "view.h"

#include <cmath>

#include <Eigen/Geometry>

namespace rcvsim::render {

ViewCamera ViewCamera::look(const Eigen::Vector3f& eye, const Eigen::Vector3f& forward,
                            const Eigen::Vector3f& up, float fov_deg, float aspect,
                            float near_plane, float far_plane, int viewport_height) {
  const Eigen::Vector3f f = forward.normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.row(0) << s.transpose(), -s.dot(eye);
  view.row(1) << u.transpose(), -u.dot(eye);
  view.row(2) << -f.transpose(), f.dot(eye);
  const float t = std::tan(0.5f * fov_deg * float(M_PI) / 180.0f);
  Eigen::Matrix4f proj = Eigen::Matrix4f::Zero();
  proj(0, 0) = 1.0f / (aspect * t);
  proj(1, 1) = 1.0f / t;
  proj(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
  proj(2, 3) = -2.0f * far_plane * near_plane / (far_plane - near_plane);
  proj(3, 2) = -1.0f;

  ViewCamera c;
  c.view_proj = proj * view;
  c.eye = eye;
  c.near_plane = near_plane;
  c.far_plane = far_plane;
  c.pixels_per_radian = float(viewport_height) / (2.0f * t);
  // Gribb-Hartmann: each clip plane is the last row plus or minus another row.
  const Eigen::Matrix4f& m = c.view_proj;
  for (int i = 0; i < 3; ++i) {
    c.planes[2 * i] = m.row(3).transpose() + m.row(i).transpose();
    c.planes[2 * i + 1] = m.row(3).transpose() - m.row(i).transpose();
  }
  return c;
}

bool ViewCamera::sees(const Box3& box) const {
  if (box.empty() || box.distance(eye) > far_plane) return false;
  for (const Eigen::Vector4f& p : planes) {
    const Eigen::Vector3f corner(p.x() > 0 ? box.max.x() : box.min.x(),
                                 p.y() > 0 ? box.max.y() : box.min.y(),
                                 p.z() > 0 ? box.max.z() : box.min.z());
    if (p.head<3>().dot(corner) + p.w() < 0) return false;
  }
  return true;
}

}  // namespace rcvsim::render
