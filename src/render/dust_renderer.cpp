#include "dust_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "shaders.h"

namespace rcvsim::render {

Result<DustRenderer> DustRenderer::create(const Eigen::Vector3f& light,
                                          const Eigen::Vector3f& fog_color, float fog_density) {
  auto program = buildProgram("dust", shaders::kDustVertex, shaders::kDustFragment);
  if (!program) return program.errors();
  DustRenderer d;
  d.program_ = program.value();
  d.view_proj_ = glGetUniformLocation(d.program_, "u_view_proj");
  d.eye_ = glGetUniformLocation(d.program_, "u_eye");
  d.near_ = glGetUniformLocation(d.program_, "u_near");
  glProgramUniform3fv(d.program_, glGetUniformLocation(d.program_, "u_light"), 1, light.data());
  glProgramUniform3fv(d.program_, glGetUniformLocation(d.program_, "u_fog_color"), 1,
                      fog_color.data());
  glProgramUniform1f(d.program_, glGetUniformLocation(d.program_, "u_fog_density"), fog_density);
  glCreateBuffers(1, &d.vbo_);
  glCreateVertexArrays(1, &d.vao_);
  glVertexArrayVertexBuffer(d.vao_, 0, d.vbo_, 0, sizeof(Sprite));
  glVertexArrayBindingDivisor(d.vao_, 0, 1);  // one sprite per instance, 4 corners each
  for (GLuint a = 0; a < 2; ++a) {
    glEnableVertexArrayAttrib(d.vao_, a);
    glVertexArrayAttribFormat(d.vao_, a, 4, GL_FLOAT, GL_FALSE, a * 16);
    glVertexArrayAttribBinding(d.vao_, a, 0);
  }
  return d;
}

DustRenderer& DustRenderer::operator=(DustRenderer&& other) noexcept {
  std::swap(sprites_, other.sprites_);
  std::swap(program_, other.program_);
  std::swap(vao_, other.vao_);
  std::swap(vbo_, other.vbo_);
  view_proj_ = other.view_proj_, eye_ = other.eye_, near_ = other.near_;
  return *this;
}

DustRenderer::~DustRenderer() {
  if (program_) glDeleteProgram(program_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
}

void DustRenderer::setSprites(const std::vector<DustSnapshot>& dust) {
  sprites_.clear();
  for (const DustSnapshot& d : dust) {
    const float opacity = float(std::clamp(d.opacity, 0.0, 1.0));
    if (opacity <= 0.0f || !(d.radius > 0.0) || !d.position.allFinite()) continue;
    sprites_.push_back({{float(d.position.x()), float(d.position.y()), float(d.position.z())},
                        float(d.radius),
                        {float(d.colour.x()), float(d.colour.y()), float(d.colour.z()), opacity}});
  }
}

namespace {

constexpr float kPixelsPerSprite = 200.0f;

// A number in [0, 1) from the sprite's 0.25 m cell: the same while it drifts inside the cell.
float cellHash(const float* p) {
  uint32_t h = 2166136261u;
  for (int i = 0; i < 3; ++i) {
    h ^= uint32_t(int32_t(std::floor(p[i] * 4.0f)));
    h *= 16777619u;
    h ^= h >> 15;
  }
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return float(h >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

// Every sprite whose disc holds the eye covers the whole view, and a camera inside a cloud has
// several of them: one veil, as opaque as they are together, stands for them (drawn as the
// nearest of them), so the view blends one screenful of them instead of one each.
void DustRenderer::mergeAroundTheEye() {
  auto around = [&](const Candidate& c) {
    return c.sprite >= 0 && c.distance < sprites_[size_t(c.sprite)].radius;
  };
  if (std::count_if(order_.begin(), order_.end(), around) < 2) return;
  float through = 1.0f;                              // light let through the sprites so far
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();  // premultiplied, composited back to front
  const Candidate* nearest = nullptr;
  for (const Candidate& c : order_) {
    if (!around(c)) continue;
    const Sprite& s = sprites_[size_t(c.sprite)];
    const float a = s.color[3];
    colour = Eigen::Vector3f(s.color[0], s.color[1], s.color[2]) * a + (1.0f - a) * colour;
    through *= 1.0f - a;
    nearest = &c;  // sorted far to near: the last is the nearest
  }
  veil_ = sprites_[size_t(nearest->sprite)];
  const float alpha = 1.0f - through;
  for (int k = 0; k < 3; ++k) veil_.color[k] = colour[k] / std::max(alpha, 1e-6f);
  veil_.color[3] = alpha;
  const Candidate merged{nearest->distance, -1, nearest->pixels};
  order_.erase(std::remove_if(order_.begin(), order_.end(), around), order_.end());
  // the veil goes where its nearest sprite was: in front of every other sprite about the eye
  const auto at = std::find_if(order_.begin(), order_.end(),
                               [&](const Candidate& c) { return c.distance < merged.distance; });
  order_.insert(at, merged);
}

void DustRenderer::draw(const ViewCamera& camera, int viewport_w, int viewport_h, float overdraw,
                        DrawCounters& counters) {
  if (sprites_.empty()) return;
  order_.clear();
  for (int i = 0; i < int(sprites_.size()); ++i) {
    const Sprite& s = sprites_[i];
    const Eigen::Vector3f p(s.position[0], s.position[1], s.position[2]);
    const float distance = (p - camera.eye).norm();
    if (distance - s.radius > camera.far_plane) continue;
    bool inside = true;  // the planes are not normalised: scale the radius by their normals
    for (const Eigen::Vector4f& plane : camera.planes)
      if (plane.head<3>().dot(p) + plane.w() < -s.radius * plane.head<3>().norm()) {
        inside = false;
        break;
      }
    if (!inside) continue;
    // the octagon's area on screen, at most the viewport: w is the depth along the view axis
    const float w = camera.view_proj.row(3).dot(p.homogeneous());
    const float r_px = s.radius * camera.pixels_per_radian / std::max(w, camera.near_plane);
    const float area = float(viewport_w) * float(viewport_h);
    order_.push_back({distance, i, std::min(3.31f * r_px * r_px, area)});
  }
  if (order_.empty()) return;
  // back to front: "over" blending needs the far sprites first
  std::sort(order_.begin(), order_.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance > b.distance || (a.distance == b.distance && a.sprite < b.sprite);
  });
  mergeAroundTheEye();
  float fragments = 0;
  for (const Candidate& c : order_) fragments += c.pixels;
  const float budget = overdraw * float(viewport_w) * float(viewport_h);
  if (!(budget > 0.0f)) return;  // no budget: no dust
  // each sprite also costs its set-up, whatever its size: a small window keeps at most one per
  // kPixelsPerSprite of its area (a 256x144 window: 180), thinned the same way
  const float sprite_budget = float(viewport_w) * float(viewport_h) / kPixelsPerSprite;
  const float keep = std::min({1.0f, budget / fragments, sprite_budget / float(order_.size())});
  visible_.clear();
  for (const Candidate& c : order_) {
    if (c.sprite < 0) {  // the veil stands for sprites already: never thinned
      visible_.push_back(veil_);
      continue;
    }
    Sprite s = sprites_[c.sprite];
    if (keep < 1.0f && cellHash(s.position) >= keep) continue;
    // n sprites of opacity a let through (1 - a)^n; each of the n keep kept ones stands for
    // 1 / keep of them, at its centre exactly, within 0.02 at half its falloff
    if (keep < 1.0f) s.color[3] = 1.0f - std::pow(1.0f - s.color[3], 1.0f / keep);
    visible_.push_back(s);
  }
  if (visible_.empty()) return;
  glNamedBufferData(vbo_, GLsizeiptr(visible_.size() * sizeof(Sprite)), visible_.data(),
                    GL_STREAM_DRAW);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  // premultiplied colour; the target's alpha stays as the opaque scene left it
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(program_);
  glUniformMatrix4fv(view_proj_, 1, GL_FALSE, camera.view_proj.data());
  glUniform3fv(eye_, 1, camera.eye.data());
  glUniform1f(near_, camera.near_plane);
  glBindVertexArray(vao_);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(visible_.size()));
  counters.draw_calls += 1;
  counters.triangles += int64_t(visible_.size()) * 6;
}

}  // namespace rcvsim::render
