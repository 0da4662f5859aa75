#include "hud_compositor.h"

#include <string>
#include <utility>

#include "shaders.h"

namespace rcvsim::render {

HudCompositor::HudCompositor(int width, int height) : width_(width), height_(height) {
  glCreateBuffers(1, &vbo_);
  glCreateVertexArrays(1, &vao_);
  glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(QuadVertex));
  glEnableVertexArrayAttrib(vao_, 0);
  glVertexArrayAttribFormat(vao_, 0, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao_, 0, 0);
  glEnableVertexArrayAttrib(vao_, 1);
  glVertexArrayAttribFormat(vao_, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8);
  glVertexArrayAttribBinding(vao_, 1, 0);
}

HudCompositor::~HudCompositor() {
  for (GLuint p : {quad_, image_}) glDeleteProgram(p);
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
}

Result<std::unique_ptr<HudCompositor>> HudCompositor::create(int width, int height) {
  std::unique_ptr<HudCompositor> hud(new HudCompositor(width, height));
  auto quad = buildProgram("hud", shaders::kQuadVertex, shaders::kQuadFragment);
  if (!quad) return quad.errors();
  hud->quad_ = quad.value();
  auto image = buildProgram("hud_image", shaders::kQuadVertex, shaders::kImageFragment);
  if (!image) return image.errors();
  hud->image_ = image.value();
  for (GLuint p : {hud->quad_, hud->image_})
    glProgramUniform2f(p, glGetUniformLocation(p, "u_screen"), float(width), float(height));
  return hud;
}

void HudCompositor::pushQuad(std::vector<QuadVertex>& out, const HudQuad& q) {
  for (const auto& [x, y] : {std::pair{q.x0, q.y0},
                             {q.x1, q.y0},
                             {q.x1, q.y1},
                             {q.x0, q.y0},
                             {q.x1, q.y1},
                             {q.x0, q.y1}})
    out.push_back({x, y, q.rgba});
}

// respecifying orphans the storage earlier draws of this frame still read
void HudCompositor::upload(const std::vector<QuadVertex>& vertices) {
  glNamedBufferData(vbo_, GLsizeiptr(vertices.size() * sizeof(QuadVertex)), vertices.data(),
                    GL_STREAM_DRAW);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
}

void HudCompositor::copyPictures(std::span<const Copy> copies, DrawCounters& counters) {
  if (copies.empty()) return;
  vertices_.clear();
  for (const Copy& c : copies) {  // the quads are in top-left screen pixels
    const float top = float(height_ - c.to.y - c.to.h);
    pushQuad(vertices_, {float(c.to.x), top, float(c.to.x + c.to.w), top + float(c.to.h), 0});
  }
  upload(vertices_);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glUseProgram(image_);
  const GLint offset = glGetUniformLocation(image_, "u_offset");
  for (size_t i = 0; i < copies.size(); ++i) {
    glBindTextureUnit(0, copies[i].texture);
    glUniform2i(offset, copies[i].from.x - copies[i].to.x, copies[i].from.y - copies[i].to.y);
    glDrawArrays(GL_TRIANGLES, GLint(i * 6), 6);
  }
  counters.draw_calls += int(copies.size());
  counters.triangles += int64_t(copies.size() * 2);
}

void HudCompositor::miniature(GLuint framebuffer, const Rect& from, const Rect& to) const {
  glBlitNamedFramebuffer(framebuffer, framebuffer, from.x, from.y, from.x + from.w, from.y + from.h,
                         to.x, to.y, to.x + to.w, to.y + to.h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

void HudCompositor::overlay(const std::vector<HudQuad>& quads, DrawCounters& counters) {
  vertices_.clear();
  for (const HudQuad& q : quads) pushQuad(vertices_, q);
  upload(vertices_);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(quad_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_.size()));
  counters.draw_calls += 1;
  counters.triangles += int64_t(vertices_.size() / 3);
}

}  // namespace rcvsim::render
