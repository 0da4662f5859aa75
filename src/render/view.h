// One camera's matrices and frustum (internal).
#pragma once

#include <Eigen/Core>
#include <array>

namespace rcvsim::render {

/// Axis-aligned box in world space.
struct Box3 {
  Eigen::Vector3f min{1e30f, 1e30f, 1e30f};
  Eigen::Vector3f max{-1e30f, -1e30f, -1e30f};
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return min.x() > max.x(); }
  /// Distance from `p` to the box (0 inside).
  float distance(const Eigen::Vector3f& p) const {
    return (min - p).cwiseMax(p - max).cwiseMax(0.0f).norm();
  }
};

/// Everything a pass needs to know about its camera.
struct ViewCamera {
  Eigen::Matrix4f view_proj;
  Eigen::Vector3f eye;
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  float pixels_per_radian = 500.0f;       // viewport height / (2 tan(fov / 2)): sets terrain LOD
  std::array<Eigen::Vector4f, 6> planes;  // inward-facing frustum planes (a, b, c, d)

  /// Camera at `eye` looking along `forward` with `up`; fov is vertical (deg).
  static ViewCamera look(const Eigen::Vector3f& eye, const Eigen::Vector3f& forward,
                         const Eigen::Vector3f& up, float fov_deg, float aspect, float near_plane,
                         float far_plane, int viewport_height);
  /// False when the box is certainly outside the frustum or beyond the far plane.
  bool sees(const Box3& box) const;
};

}  // namespace rcvsim::render
