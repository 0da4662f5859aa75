#include "scene_batch.h"

#include <algorithm>
#include <cmath>

namespace rcvsim::render {

SceneBatch::SceneBatch() {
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

void SceneBatch::upload(const DrawList& placements) {
  vertices_.clear();
  indices_.clear();
  ranges_.clear();
  groups_.clear();
  for (const Placement& p : placements) {
    if (!p.mesh || p.mesh->indices.empty()) continue;
    ranges_.push_back({Box3{}, GLsizei(indices_.size()), 0, p.detail_group, p.stand_in});
    Range& range = ranges_.back();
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
      range.bounds.extend(world);
    }
    for (uint32_t i : mesh.indices) indices_.push_back(base + i);
    range.count = GLsizei(indices_.size()) - range.first;
    if (p.stand_in) {
      if (groups_.size() <= size_t(p.detail_group)) groups_.resize(size_t(p.detail_group) + 1);
      groups_[size_t(p.detail_group)] = range.bounds;
    }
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
  // the radius (px) of a box's bounding sphere on this view's screen
  auto pixels = [&](const Box3& b) {
    const float distance = std::max((0.5f * (b.min + b.max) - view.eye).norm(), view.near_plane);
    return 0.5f * (b.max - b.min).norm() * view.pixels_per_radian / distance;
  };
  // a group small on this view's screen shows its stand-in, a larger one its model
  std::vector<int8_t> shows_stand_in(groups_.size(), -1);
  auto standIn = [&](int group) {
    int8_t& known = shows_stand_in[size_t(group)];
    if (known < 0) known = pixels(groups_[size_t(group)]) < kDetailPixels;
    return known == 1;
  };
  for (const Range& c : ranges_) {
    if (c.detail_group >= 0 && size_t(c.detail_group) < groups_.size() &&
        standIn(c.detail_group) != c.stand_in)
      continue;
    // under half a pixel across, a piece would light a pixel now and then: it is left out
    if (!view.sees(c.bounds) || pixels(c.bounds) < kLeastPixels) continue;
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
