#include "editor_camera.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

namespace {

constexpr double kDeg = M_PI / 180.0;
// how far the ground is looked for along a ray (m), and the march's finest step
constexpr double kFarthest = 2000.0;
constexpr double kFinestStep = 0.25;

struct Frame {
  Vec3 forward, right, up;
  double tan_half;  // of the vertical field of view
};

Frame frameOf(const ViewPose& pose) {
  Frame f;
  f.forward = pose.forward.normalized();
  f.right = f.forward.cross(pose.up).normalized();
  f.up = f.right.cross(f.forward);
  f.tan_half = std::tan(0.5 * pose.fov_deg * kDeg);
  return f;
}

}  // namespace

ViewPose EditorCamera::pose() const {
  ViewPose pose;
  pose.fov_deg = 50.0;
  pose.near_plane = 0.2;
  if (top_down) {
    pose.eye = target + Vec3(0, 0, distance);
    pose.forward = -Vec3::UnitZ();
    pose.up = Vec3::UnitY();
    return pose;
  }
  pose.eye = target + distance * Vec3(std::cos(pitch) * std::cos(yaw),
                                      std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  pose.forward = (target - pose.eye).normalized();
  return pose;
}

void EditorCamera::orbit(float dx, float dy) {
  yaw -= 0.01 * dx;
  pitch = std::clamp(pitch + 0.01 * dy, 0.1, 1.5);
}

void EditorCamera::pan(float dx, float dy, int height) {
  // a pixel is this many metres at the target's distance
  const double metres = 2.0 * distance * std::tan(0.5 * pose().fov_deg * kDeg) / height;
  const ViewPose p = pose();
  const Frame f = frameOf(p);
  Vec3 across = f.right, along = top_down ? Vec3::UnitY() : Vec3(f.forward.x(), f.forward.y(), 0);
  across.z() = 0;
  if (along.norm() > 1e-6) along.normalize();
  target += metres * (-dx * across.normalized() + dy * along);
}

void EditorCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9, steps), 3.0, 800.0);
}

std::optional<ScreenPoint> projectToScreen(const ViewPose& pose, int width, int height,
                                           const Vec3& point) {
  const Frame f = frameOf(pose);
  const Vec3 d = point - pose.eye;
  const double z = d.dot(f.forward);
  if (z < pose.near_plane) return std::nullopt;
  const double aspect = double(width) / height;
  const double x = d.dot(f.right) / (z * f.tan_half * aspect);
  const double y = d.dot(f.up) / (z * f.tan_half);
  return ScreenPoint{float(0.5 * (x + 1) * width), float(0.5 * (1 - y) * height)};
}

Vec3 rayThrough(const ViewPose& pose, int width, int height, ScreenPoint pixel) {
  const Frame f = frameOf(pose);
  const double aspect = double(width) / height;
  const double x = (2.0 * pixel.x / width - 1) * f.tan_half * aspect;
  const double y = (1 - 2.0 * pixel.y / height) * f.tan_half;
  return (f.forward + x * f.right + y * f.up).normalized();
}

std::optional<Vec3> groundHit(const Heightfield& ground, const Vec3& origin,
                              const Vec3& direction) {
  auto above = [&](double t) {
    const Vec3 p = origin + t * direction;
    return p.z() - ground.heightAt(p.x(), p.y());
  };
  double last = 0.0;
  if (above(last) <= 0) return origin;
  // march, finer near the eye, then halve the step that crossed the ground
  for (double t = kFinestStep; t < kFarthest; t += std::max(kFinestStep, 0.01 * t)) {
    if (above(t) > 0) {
      last = t;
      continue;
    }
    double lo = last, hi = t;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (above(mid) > 0 ? lo : hi) = mid;
    }
    return origin + hi * direction;
  }
  return std::nullopt;
}

}  // namespace rcvsim
