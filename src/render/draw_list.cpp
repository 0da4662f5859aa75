#include "draw_list.h"

#include <cmath>

#include "view.h"

namespace rcvsim::render {

ModelPart makeCube() {
  ModelPart cube;
  cube.name = "cube";
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = float(sign);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f;
      const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f * float(sign);
      const uint32_t base = uint32_t(cube.positions.size());
      const Eigen::Vector3f corners[4] = {-u - v, u - v, u + v, -u + v};
      for (const Eigen::Vector3f& corner : corners) {
        cube.positions.push_back(n * 0.5f + corner);
        cube.normals.push_back(n);
      }
      cube.indices.insert(cube.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return cube;
}

ModelPart makeSphere() {
  ModelPart sphere;
  sphere.name = "sphere";
  constexpr int kRings = 7, kSegments = 12;
  for (int r = 0; r <= kRings; ++r)
    for (int s = 0; s <= kSegments; ++s) {
      const float theta = float(M_PI) * r / kRings, phi = 2.0f * float(M_PI) * s / kSegments;
      const Eigen::Vector3f p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      sphere.positions.push_back(p);
      sphere.normals.push_back(p);
    }
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const uint32_t a = r * (kSegments + 1) + s, b = a + kSegments + 1;
      sphere.indices.insert(sphere.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return sphere;
}

ModelPart makeConvexHull(const std::vector<Eigen::Vector3f>& points) {
  ModelPart hull;
  hull.name = "hull";
  const size_t n = points.size();
  if (n > 64 || n < 4) {
    Box3 box;
    for (const auto& p : points) box.extend(p);
    ModelPart cube = makeCube();
    if (box.empty()) return cube;
    for (auto& p : cube.positions)
      p = 0.5f * (box.min + box.max) + p.cwiseProduct(box.max - box.min);
    return cube;
  }
  // A triple is a face when every other point lies on one side of its plane; few points
  // per debris piece make this brute force cheaper than a general hull algorithm.
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : points) centre += p / float(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        Eigen::Vector3f normal = (points[j] - points[i]).cross(points[k] - points[i]);
        const float len = normal.norm();
        if (len < 1e-9f) continue;
        normal /= len;
        const float eps = 1e-5f;
        bool front = false, back = false;
        for (size_t m = 0; m < n && !(front && back); ++m) {
          const float d = normal.dot(points[m] - points[i]);
          front |= d > eps;
          back |= d < -eps;
        }
        if (front && back) continue;
        if (normal.dot(centre - points[i]) > 0) normal = -normal;
        const bool flip = normal.dot((points[j] - points[i]).cross(points[k] - points[i])) < 0;
        const uint32_t base = uint32_t(hull.positions.size());
        for (size_t idx : {i, flip ? k : j, flip ? j : k}) {
          hull.positions.push_back(points[idx]);
          hull.normals.push_back(normal);
        }
        hull.indices.insert(hull.indices.end(), {base, base + 1, base + 2});
      }
  return hull;
}

}  // namespace rcvsim::render
