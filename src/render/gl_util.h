// Small helpers shared by the renderer's parts (internal).
#pragma once

#include <cstdint>
#include <string>

#include "gl.h"
#include "rcvsim/core/result.h"

namespace rcvsim::render {

/// The vertex of every lit mesh: terrain, bodies and models share one program and layout.
struct Vertex {
  float position[3];  // world (m)
  float normal[3];    // unit
  uint8_t rgba[4];    // base colour; alpha 0 marks a track belt (striped by `belt`)
  float belt;         // distance along the belt (m) including the scroll
};
static_assert(sizeof(Vertex) == 32);

/// Describes `Vertex` to `vao` reading `vbo` (and indices from `ibo`).
void bindVertexLayout(GLuint vao, GLuint vbo, GLuint ibo);
/// Compiles and links a program; the error carries the driver's log under `name`.
Result<GLuint> buildProgram(const std::string& name, const char* vertex, const char* fragment);

/// Counters a pass accumulates.
struct DrawCounters {
  int draw_calls = 0;
  int64_t triangles = 0;
};

}  // namespace rcvsim::render
