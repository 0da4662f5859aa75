// Plants and rocks (internal): one shared mesh per kind drawn instanced, culled per view by
// ground cell, small kinds only near the camera.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gl_util.h"
#include "rcvsim/world/vegetation.h"
#include "view.h"

namespace rcvsim::render {

class VegetationRenderer {
 public:
  /// Meshes come from `assets_dir`'s grass, bush, tree and rock models; without a folder, or
  /// for a model that does not load (warned once), a box of about the model's size stands in.
  /// `program` is the plant program (shaders.h), owned by the caller; `wind_speed` (m/s) bounds
  /// how far the plants sway out of their culling cells.
  VegetationRenderer(const std::vector<Plant>& plants, const std::string& assets_dir,
                     GLuint program, double wind_speed);
  ~VegetationRenderer();
  VegetationRenderer(const VegetationRenderer&) = delete;
  VegetationRenderer& operator=(const VegetationRenderer&) = delete;

  /// Draws what `view` sees with the plant program bound (its lighting and wind uniforms set).
  /// Small windows draw grass and bushes over a shorter distance.
  void draw(const ViewCamera& view, bool small, DrawCounters& counters) const;

 private:
  struct Instance {
    float place[4];  // foot x, y, z, yaw
    float shape[3];  // scale, shade, rank
  };
  struct Cell {
    Box3 bounds;
    GLuint first = 0;  // first instance
    GLsizei count = 0;
  };
  struct Kind {
    GLint base_vertex = 0;
    uintptr_t index_offset = 0;  // bytes
    GLsizei index_count = 0;
    float height = 1.0f;  // model height (m)
    float radius = 0.0f;  // farthest vertex from the model's vertical axis (m)
    std::vector<Cell> cells;
  };
  void addMesh(PlantKind kind, const std::string& assets_dir, std::vector<Vertex>& vertices,
               std::vector<uint32_t>& indices);
  std::vector<Instance> placeInstances(const std::vector<Plant>& plants, double wind_speed);
  void upload(const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
              const std::vector<Instance>& instances);

  std::array<Kind, kPlantKinds> kinds_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, ibo_ = 0, instance_vbo_ = 0;
  GLint sway_ = -1, height_ = -1, fade_ = -1, thin_ = -1;
};

}  // namespace rcvsim::render
