// Everything that moves, baked into one world-space buffer per frame (internal). One upload
// serves every view; views cull it by ground cell and draw it in one call.
#pragma once

#include <vector>

#include "gl_util.h"
#include "rcvsim/render/model.h"
#include "view.h"

namespace rcvsim::render {

/// A mesh placed in the world for one frame: world = rotation * (scale .* local) + translation.
struct Placement {
  const ModelPart* mesh = nullptr;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();
  uint32_t rgba = 0;  // 0 keeps the mesh's own colour
  bool belt = false;  // striped track belt, scrolled by belt_offset (m)
  float belt_offset = 0.0f;
};

/// Unit cube (-0.5 .. 0.5), flat-shaded.
ModelPart makeCube();
/// Unit sphere, smooth-shaded.
ModelPart makeSphere();
/// Flat-shaded convex hull of up to 64 points (their bounding box beyond that).
ModelPart makeConvexHull(const std::vector<Eigen::Vector3f>& points);

class SceneBatch {
 public:
  /// Cells of `cell_size` metres from (min_x, min_y); things outside go to the border cells.
  SceneBatch(float min_x, float min_y, float cell_size, int cells_x, int cells_y);
  ~SceneBatch();
  SceneBatch(const SceneBatch&) = delete;
  SceneBatch& operator=(const SceneBatch&) = delete;

  /// Starts a new frame.
  void clear() { pending_.clear(); }
  /// Adds a placement for this frame.
  void add(const Placement& p);
  /// Transforms everything added since clear() and uploads it.
  void upload();
  /// Draws the cells `view` sees. Expects the lit program to be bound.
  void draw(const ViewCamera& view, DrawCounters& counters) const;

 private:
  struct Cell {
    Box3 bounds;
    GLsizei first = 0;  // index of the first index
    GLsizei count = 0;
  };
  int cellOf(const Eigen::Vector3f& p) const;

  float min_x_, min_y_, cell_size_;
  int cells_x_, cells_y_;
  std::vector<std::pair<int, Placement>> pending_;
  std::vector<Cell> cells_;
  std::vector<Vertex> vertices_;
  std::vector<uint32_t> indices_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
};

}  // namespace rcvsim::render
