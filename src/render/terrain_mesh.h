// The heightfield as square chunks with per-view level of detail and culling (internal).
#pragma once

#include <array>
#include <vector>

#include "gl_util.h"
#include "rcvsim/core/heightfield.h"
#include "rcvsim/world/surface.h"
#include "view.h"

namespace rcvsim::render {

/// Chunks of kChunkQuads x kChunkQuads cells, each in its own compact vertex range of one
/// buffer (llvmpipe shades those faster than one big shared grid). Every level of detail
/// halves the resolution; skirts hide the cracks between neighbours at different levels.
class TerrainMesh {
 public:
  static constexpr int kChunkQuads = 32;
  static constexpr int kLevels = 6;  // steps 1, 2, 4, .. 32 samples

  /// The ground is coloured by the surface layer at each sample (see groundColour).
  TerrainMesh(const Heightfield& terrain, const std::vector<SurfaceLayer>& surfaces);
  ~TerrainMesh();
  TerrainMesh(const TerrainMesh&) = delete;
  TerrainMesh& operator=(const TerrainMesh&) = delete;

  /// Draws the chunks `view` sees, each at the coarsest level whose height error stays under
  /// `pixel_error` on screen. Expects the ground program to be bound.
  void draw(const ViewCamera& view, float pixel_error, DrawCounters& counters) const;

 private:
  struct Chunk {
    Box3 bounds;
    GLint base_vertex = 0;
    std::array<float, kLevels> error{};  // largest height error at each level (m)
  };
  std::vector<Chunk> chunks_;
  std::array<GLsizei, kLevels> level_count_{};     // indices per level
  std::array<uintptr_t, kLevels> level_offset_{};  // byte offset of each level's indices
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
};

/// Height of the sample nearest to a world point (for standing things on the ground).
float nearestSampleHeight(const Heightfield& terrain, double x, double y);

}  // namespace rcvsim::render
