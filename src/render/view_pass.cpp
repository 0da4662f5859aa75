#include "view_pass.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "gl_util.h"
#include "shaders.h"

namespace rcvsim::render {

ViewPass::ViewPass(const RendererSettings& settings, const Heightfield& ground,
                   const Scenery& scenery)
    : pixel_error_(settings.terrain_pixel_error), dust_overdraw_(settings.dust_overdraw) {
  terrain_.emplace(ground, scenery.surfaces);
  markers_.setGround(ground);
  batch_.emplace();
  glCreateVertexArrays(1, &empty_vao_);
  buildSkyDome();
}

ViewPass::~ViewPass() {
  for (GLuint p : {lit_, ground_, plant_, sky_, sun_}) glDeleteProgram(p);
  for (GLuint vao : {empty_vao_, dome_vao_}) glDeleteVertexArrays(1, &vao);
  for (GLuint buffer : {dome_vbo_, dome_ibo_}) glDeleteBuffers(1, &buffer);
}

// Rings of directions from the horizon to the zenith, close near the horizon where the sky's
// gradient changes fastest: linear between them, its colour is within a grey level of the
// square root the shader takes (0.5 degrees above the horizon it is 0.09 of the way up). None
// below the horizon: a dome down to the nadir had every pixel of the ground depth-tested again.
void ViewPass::buildSkyDome() {
  constexpr float kRingsDeg[] = {0, 0.5f, 1.5f, 3, 5, 8, 12, 17, 23, 30, 40, 52, 66, 80, 90};
  constexpr int kRings = int(std::size(kRingsDeg)), kAround = 32;
  std::vector<float> directions;
  for (float elevation : kRingsDeg)
    for (int a = 0; a < kAround; ++a) {
      const float e = elevation * float(M_PI) / 180.0f, azimuth = 2.0f * float(M_PI) * a / kAround;
      directions.insert(directions.end(), {std::cos(e) * std::cos(azimuth),
                                           std::cos(e) * std::sin(azimuth), std::sin(e)});
    }
  std::vector<uint32_t> indices;
  for (int r = 0; r + 1 < kRings; ++r)
    for (int a = 0; a < kAround; ++a) {
      const uint32_t p = uint32_t(r * kAround + a), q = uint32_t(r * kAround + (a + 1) % kAround);
      indices.insert(indices.end(), {p, q, p + kAround, q, q + kAround, p + kAround});
    }
  dome_indices_ = GLsizei(indices.size());
  glCreateBuffers(1, &dome_vbo_);
  glNamedBufferStorage(dome_vbo_, GLsizeiptr(directions.size() * sizeof(float)), directions.data(),
                       0);
  glCreateBuffers(1, &dome_ibo_);
  glNamedBufferStorage(dome_ibo_, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), 0);
  glCreateVertexArrays(1, &dome_vao_);
  glVertexArrayVertexBuffer(dome_vao_, 0, dome_vbo_, 0, 3 * sizeof(float));
  glVertexArrayElementBuffer(dome_vao_, dome_ibo_);
  glEnableVertexArrayAttrib(dome_vao_, 0);
  glVertexArrayAttribFormat(dome_vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(dome_vao_, 0, 0);
}

Result<std::unique_ptr<ViewPass>> ViewPass::create(const RendererSettings& settings,
                                                   const Heightfield& ground,
                                                   const Scenery& scenery) {
  std::unique_ptr<ViewPass> pass(new ViewPass(settings, ground, scenery));
  if (Status built = pass->buildPrograms(); !built) return built.errors();
  pass->vegetation_.emplace(scenery.plants, settings.assets_dir, pass->plant_,
                            scenery.wind.head<2>().norm());
  const Eigen::Vector2f wind = scenery.wind.head<2>().cast<float>();
  glProgramUniform2fv(pass->plant_, glGetUniformLocation(pass->plant_, "u_wind"), 1, wind.data());
  if (Status lit = pass->setLight(settings.light); !lit) return lit.errors();
  return pass;
}

Status ViewPass::buildPrograms() {
  std::vector<Error> errors;
  auto program = [&](const char* name, const std::string& vs, const char* fs) -> GLuint {
    auto p = buildProgram(name, vs.c_str(), fs);
    if (p) return p.value();
    errors.insert(errors.end(), p.errors().begin(), p.errors().end());
    return 0;
  };
  const std::string lit_header = std::string("#version 450 core\n") + shaders::kLighting;
  lit_ = program("lit", lit_header + shaders::kLitVertex, shaders::kLitFragment);
  ground_ = program("ground", lit_header + shaders::kGroundVertex, shaders::kColourFragment);
  plant_ = program("plant", lit_header + shaders::kPlantVertex, shaders::kColourFragment);
  sky_ = program("sky", shaders::kSkyVertex, shaders::kColourFragment);
  sun_ = program("sun", shaders::kSunVertex, shaders::kSunFragment);
  if (!errors.empty()) return errors;
  return Ok{};
}

Status ViewPass::setLight(const SceneLight& light) {
  const Eigen::Vector3f sun = light.sun_direction.normalized().cast<float>();
  const Eigen::Vector3f sun_colour = toFloat(light.sun_colour);
  const Eigen::Vector3f sky_colour = toFloat(light.sky_colour);
  const Eigen::Vector3f fog = toFloat(light.fog_colour);
  fog_colour_ = fog;
  // exp(-(d k)^2) = 2 % at the fog distance
  const float density = 1.978f / float(std::max(1.0, light.fog_distance));
  for (GLuint p : {lit_, ground_, plant_, sky_, sun_}) {
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sun_dir"), 1, sun.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sun_color"), 1, sun_colour.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sky_color"), 1, sky_colour.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_fog_color"), 1, fog.data());
    glProgramUniform1f(p, glGetUniformLocation(p, "u_fog_density"), density);
  }
  // dust scatters: lit like an upward surface half turned to the sun, plus the sky
  const Eigen::Vector3f dust_light =
      sun_colour * (0.5f + 0.5f * std::max(sun.z(), 0.0f)) + sky_colour * 0.7f;
  auto made = DustRenderer::create(dust_light, fog, density);
  if (!made) return made.errors();
  dust_ = std::move(made.value());
  return markers_.build(density);
}

void ViewPass::prepare(const DrawList& scene, const SimSnapshot& snapshot, double time) {
  batch_->upload(scene);
  dust_.setSprites(snapshot.dust);
  markers_.setObjectives(snapshot.objectives);
  time_ = float(time);
}

// binds `program` with this camera's view-projection and eye (a program without an eye ignores it)
void ViewPass::useCamera(GLuint program, const ViewCamera& camera) const {
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "u_view_proj"), 1, GL_FALSE,
                     camera.view_proj.data());
  glUniform3fv(glGetUniformLocation(program, "u_eye"), 1, camera.eye.data());
}

// where nothing else was drawn (depth still 1) above the horizon: the dome; then the sun's glow
// added. Below the horizon the sky is the fog's colour, which clear() left.
void ViewPass::drawSky(const ViewCamera& camera, DrawCounters& counters) const {
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  useCamera(sky_, camera);
  glBindVertexArray(dome_vao_);
  glDrawElements(GL_TRIANGLES, dome_indices_, GL_UNSIGNED_INT, nullptr);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
  useCamera(sun_, camera);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  counters.draw_calls += 2;
  counters.triangles += dome_indices_ / 3 + 2;
}

void ViewPass::clear(const Rect& viewport) const {
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.w, viewport.h);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClearColor(fog_colour_.x(), fog_colour_.y(), fog_colour_.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void ViewPass::draw(const ViewCamera& camera, bool small, const Rect& viewport,
                    DrawCounters& counters) {
  glViewport(viewport.x, viewport.y, viewport.w, viewport.h);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  useCamera(lit_, camera);
  batch_->draw(camera, counters);  // the vehicle first: it hides much of the ground behind it

  useCamera(plant_, camera);
  glUniform1f(glGetUniformLocation(plant_, "u_time"), time_);
  vegetation_->draw(camera, small, counters);

  useCamera(ground_, camera);
  terrain_->draw(camera, float(pixel_error_), counters);

  drawSky(camera, counters);

  // translucent last: depth-tested against the scene (and the slots' pictures' depth 0)
  markers_.draw(camera, float(pixel_error_), counters);  // over the sky too
  dust_.draw(camera, viewport.w, viewport.h, float(dust_overdraw_), counters);
}

}  // namespace rcvsim::render
