// Everything that moves, baked into one world-space buffer per frame (internal). One upload
// serves every view; each view culls it placement by placement and draws what is left in one
// call. (Culled by ground cell, every camera on the vehicle drew the whole vehicle, 7 000 of
// the 8 000 triangles of a small view.)
#pragma once

#include <vector>

#include "draw_list.h"
#include "gl_util.h"
#include "view.h"

namespace rcvsim::render {

class SceneBatch {
 public:
  SceneBatch();
  ~SceneBatch();
  SceneBatch(const SceneBatch&) = delete;
  SceneBatch& operator=(const SceneBatch&) = delete;

  /// Transforms this frame's placements into world space and uploads them.
  void upload(const DrawList& placements);
  /// Draws the placements `view` sees. Expects the lit program to be bound.
  void draw(const ViewCamera& view, DrawCounters& counters) const;

 private:
  struct Range {  // one placement's triangles
    Box3 bounds;
    GLsizei first = 0;  // index of the first index
    GLsizei count = 0;
    int detail_group = -1;
    bool stand_in = false;
  };
  std::vector<Range> ranges_;
  std::vector<Box3> groups_;  // by detail group: the bounds of its stand-in
  std::vector<Vertex> vertices_;
  std::vector<uint32_t> indices_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
};

}  // namespace rcvsim::render
