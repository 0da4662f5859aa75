#include "scene_batch.h"

#include <algorithm>
#include <cmath>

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

SceneBatch::SceneBatch(float min_x, float min_y, float cell_size, int cells_x, int cells_y)
    : min_x_(min_x), min_y_(min_y), cell_size_(cell_size), cells_x_(cells_x), cells_y_(cells_y) {
  glCreateBuffers(1, &vbo_);
  glCreateBuffers(1, &ibo_);
  glCreateVertexArrays(1, &vao_);
  bindVertexLayout(vao_, vbo_, ibo_);
}

SceneBatch::~SceneBatch() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ibo_);
}

int SceneBatch::cellOf(const Eigen::Vector3f& p) const {
  const int cx = std::clamp(int(std::floor((p.x() - min_x_) / cell_size_)), 0, cells_x_ - 1);
  const int cy = std::clamp(int(std::floor((p.y() - min_y_) / cell_size_)), 0, cells_y_ - 1);
  return cy * cells_x_ + cx;
}

void SceneBatch::add(const Placement& p) {
  if (p.mesh && !p.mesh->indices.empty()) pending_.emplace_back(cellOf(p.translation), p);
}

void SceneBatch::upload() {
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  vertices_.clear();
  indices_.clear();
  cells_.clear();
  int current = -1;
  for (const auto& [cell, p] : pending_) {
    if (cell != current) {
      cells_.push_back({Box3{}, GLsizei(indices_.size()), 0});
      current = cell;
    }
    Cell& c = cells_.back();
    const ModelPart& mesh = *p.mesh;
    const Eigen::Vector4f color =
        p.rgba ? Eigen::Vector4f(float(p.rgba & 0xff), float(p.rgba >> 8 & 0xff),
                                 float(p.rgba >> 16 & 0xff), 255.0f) /
                     255.0f
               : mesh.color;
    const uint8_t rgba[4] = {uint8_t(std::clamp(color.x(), 0.0f, 1.0f) * 255),
                             uint8_t(std::clamp(color.y(), 0.0f, 1.0f) * 255),
                             uint8_t(std::clamp(color.z(), 0.0f, 1.0f) * 255),
                             uint8_t(p.belt ? 0 : 255)};
    const Eigen::Vector3f inverse_scale = p.scale.cwiseInverse();
    const uint32_t base = uint32_t(vertices_.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      const Eigen::Vector3f local = mesh.positions[v].cwiseProduct(p.scale);
      const Eigen::Vector3f world = p.rotation * local + p.translation;
      const Eigen::Vector3f n =
          (p.rotation * mesh.normals[v].cwiseProduct(inverse_scale)).normalized();
      // a box belt runs backwards over its top, like the real one seen from above
      const float belt = (v < mesh.belt_u.size() ? mesh.belt_u[v] : -local.x()) + p.belt_offset;
      vertices_.push_back({{world.x(), world.y(), world.z()},
                           {n.x(), n.y(), n.z()},
                           {rgba[0], rgba[1], rgba[2], rgba[3]},
                           belt});
      c.bounds.extend(world);
    }
    for (uint32_t i : mesh.indices) indices_.push_back(base + i);
    c.count = GLsizei(indices_.size()) - c.first;
  }
  // orphan and refill: the previous frame's draws may still read the old storage
  glNamedBufferData(vbo_, GLsizeiptr(vertices_.size() * sizeof(Vertex)), vertices_.data(),
                    GL_STREAM_DRAW);
  glNamedBufferData(ibo_, GLsizeiptr(indices_.size() * sizeof(uint32_t)), indices_.data(),
                    GL_STREAM_DRAW);
}

void SceneBatch::draw(const ViewCamera& view, DrawCounters& counters) const {
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  for (const Cell& c : cells_) {
    if (!view.sees(c.bounds)) continue;
    const GLsizei end_of_last =
        counts.empty() ? -1
                       : GLsizei(reinterpret_cast<uintptr_t>(offsets.back()) / 4) + counts.back();
    if (end_of_last == c.first) {
      counts.back() += c.count;  // neighbours in the buffer merge into one range
    } else {
      counts.push_back(c.count);
      offsets.push_back(reinterpret_cast<const void*>(uintptr_t(c.first) * 4));
    }
    counters.triangles += c.count / 3;
  }
  if (counts.empty()) return;
  glBindVertexArray(vao_);
  glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                      GLsizei(counts.size()));
  counters.draw_calls += 1;
}

}  // namespace rcvsim::render
