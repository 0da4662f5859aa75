#include "marker_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <iterator>

#include "rcvsim/hud/objective_colours.h"

namespace rcvsim::render {

namespace {

// Unlit and flat: a vertex turns its sideways offset to face the camera (beacons and chevrons
// stand upright in every view), the fog fades it as it hides the scene behind it, and the
// x-ray pass lands just in front of the near plane's depth, so it shows over everything except
// the HUD's kept camera slots, whose depth is 0. Everything rides above the ground by a little
// more than the terrain's level of detail may raise it at that distance (u_lift: metres, and
// metres per metre away), which keeps ribbons out of the ground at every distance and in every
// view without a slope-scaled polygon offset: that one grows without bound on a ribbon seen
// edge-on and pulled distant pieces in front of walls.
constexpr const char* kMarkerVertex = R"(#version 450 core
layout(location = 0) in vec4 a_place;  // world position; w: offset sideways to the camera (m)
layout(location = 1) in vec4 a_color;  // straight alpha
layout(location = 2) in float a_hatch;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_fog_density;
uniform bool u_xray;
uniform vec2 u_lift;
out vec4 v_color;
out float v_diagonal;
flat out int v_hatch;
void main() {
  vec3 p = a_place.xyz;
  vec2 to_eye = u_eye.xy - p.xy;
  float d = length(to_eye);
  p.xy += (d > 1e-4 ? vec2(-to_eye.y, to_eye.x) / d : vec2(1.0, 0.0)) * a_place.w;
  p.z += u_lift.x + u_lift.y * distance(p, u_eye);
  gl_Position = u_view_proj * vec4(p, 1.0);
  if (u_xray) gl_Position.z = -gl_Position.w * 0.9999;
  float f = distance(p, u_eye) * u_fog_density;
  v_color = vec4(a_color.rgb, a_color.a * exp(-f * f));
  v_diagonal = (p.x + p.y) * 0.5893;  // 1.2 m stripes across the diagonal
  v_hatch = a_hatch > 0.5 ? 1 : 0;
}
)";

constexpr const char* kMarkerFragment = R"(#version 450 core
in vec4 v_color;
in float v_diagonal;
flat in int v_hatch;
out vec4 o_color;
void main() {
  float a = v_color.a;
  if (v_hatch != 0 && fract(v_diagonal) >= 0.5) a *= 0.25;
  o_color = vec4(v_color.rgb, a);
}
)";

// what lies on the ground rides this far above the finest mesh at least (m): clear of the
// creases between the ribbon's samples
constexpr float kLift = 0.04f;
constexpr double kSample = 0.5;       // longest ribbon piece: follows the ground's shape (m)
constexpr float kRibbonHalf = 0.15f;  // half the ribbon's width (m)
constexpr float kLaneCentreHalf = 0.07f;
constexpr float kStripe = 1.0f;         // no-go stripes and lane dashes (m)
constexpr double kMaxFillArea = 400.0;  // larger zones get no fill: it would cover the screen
constexpr float kBeaconHalf = 0.2f;     // half the beacon's width (m)
constexpr float kChevronTip = 2.2f;     // above the target's position (m)

uint32_t stateRgba(ObjectiveState state) {
  switch (state) {
    case ObjectiveState::Current:
      return kObjectiveCurrentRgba;
    case ObjectiveState::Done:
      return kObjectiveDoneRgba;
    case ObjectiveState::Failed:
      return kObjectiveFailedRgba;
    case ObjectiveState::Pending:
      break;
  }
  return kObjectivePendingRgba;
}

MarkerRenderer::Vertex vertex(float x, float y, float z, float side, uint32_t rgba, float alpha,
                              bool hatch = false) {
  return {{x, y, z, side},
          {uint8_t(rgba), uint8_t(rgba >> 8), uint8_t(rgba >> 16),
           uint8_t(std::lround(std::clamp(alpha, 0.0f, 1.0f) * 255.0f))},
          hatch ? 1.0f : 0.0f};
}

// the points without repeats (a closed ring also without its first point at the end)
std::vector<Eigen::Vector2d> cleaned(const std::vector<Eigen::Vector2d>& line, bool closed) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : line) {
    if (!p.allFinite()) continue;
    if (out.empty() || (p - out.back()).norm() > 1e-3) out.push_back(p);
  }
  if (closed && out.size() > 2 && (out.front() - out.back()).norm() <= 1e-3) out.pop_back();
  return out;
}

// Offsets of a ribbon's two edges from each point: mitred at corners (clamped, so a sharp
// corner does not spike), square at an open line's ends.
std::vector<Eigen::Vector2d> edgeOffsets(const std::vector<Eigen::Vector2d>& p, bool closed,
                                         double half_width) {
  const size_t n = p.size();
  auto normal = [&](size_t a, size_t b) {
    const Eigen::Vector2d d = (p[b] - p[a]).normalized();
    return Eigen::Vector2d(-d.y(), d.x());
  };
  std::vector<Eigen::Vector2d> out(n);
  for (size_t i = 0; i < n; ++i) {
    const bool has_in = closed || i > 0, has_out = closed || i + 1 < n;
    const Eigen::Vector2d in = has_in ? normal((i + n - 1) % n, i) : normal(i, i + 1);
    const Eigen::Vector2d next = has_out ? normal(i, (i + 1) % n) : in;
    Eigen::Vector2d m = in + next;
    m = m.norm() > 1e-6 ? m.normalized() : next;
    out[i] = m * (half_width / std::max(m.dot(next), 0.5));
  }
  return out;
}

// twice the signed area; 0 when the ring is not convex
double convexArea2(const std::vector<Eigen::Vector2d>& ring) {
  double area = 0;
  int sign = 0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = ring[(i + 1) % n] - ring[i],
                          b = ring[(i + 2) % n] - ring[(i + 1) % n];
    const double turn = a.x() * b.y() - a.y() * b.x();
    if (std::abs(turn) > 1e-9) {
      const int s = turn > 0 ? 1 : -1;
      if (sign != 0 && s != sign) return 0.0;
      sign = s;
    }
    area += ring[i].x() * ring[(i + 1) % n].y() - ring[(i + 1) % n].x() * ring[i].y();
  }
  return area;
}

}  // namespace

MarkerRenderer::~MarkerRenderer() {
  if (program_) glDeleteProgram(program_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
}

void MarkerRenderer::setGround(const Heightfield& ground) {
  ground_ = ground;
}

Status MarkerRenderer::build(float fog_density) {
  auto program = buildProgram("markers", kMarkerVertex, kMarkerFragment);
  if (!program) return program.errors();
  program_ = program.value();
  view_proj_loc_ = glGetUniformLocation(program_, "u_view_proj");
  eye_loc_ = glGetUniformLocation(program_, "u_eye");
  xray_loc_ = glGetUniformLocation(program_, "u_xray");
  lift_loc_ = glGetUniformLocation(program_, "u_lift");
  glProgramUniform1f(program_, glGetUniformLocation(program_, "u_fog_density"), fog_density);
  glCreateBuffers(1, &vbo_);
  glCreateVertexArrays(1, &vao_);
  glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(Vertex));
  const struct {
    GLint size;
    GLenum type;
    GLboolean normalized;
    GLuint offset;
  } attributes[] = {{4, GL_FLOAT, GL_FALSE, GLuint(offsetof(Vertex, place))},
                    {4, GL_UNSIGNED_BYTE, GL_TRUE, GLuint(offsetof(Vertex, rgba))},
                    {1, GL_FLOAT, GL_FALSE, GLuint(offsetof(Vertex, hatch))}};
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao_, a);
    glVertexArrayAttribFormat(vao_, a, attributes[a].size, attributes[a].type,
                              attributes[a].normalized, attributes[a].offset);
    glVertexArrayAttribBinding(vao_, a, 0);
  }
  return Ok{};
}

float MarkerRenderer::groundAt(double x, double y) const {
  const Heightfield& g = ground_;
  if (g.columns < 2 || g.rows < 2) return 0.0f;
  const double u = std::clamp((x - g.minX()) / g.spacing, 0.0, double(g.columns - 1));
  const double v = std::clamp((y - g.minY()) / g.spacing, 0.0, double(g.rows - 1));
  const int c = std::min(int(u), g.columns - 2), r = std::min(int(v), g.rows - 2);
  const double fx = u - c, fy = v - r;
  const double h00 = g.at(c, r), h10 = g.at(c + 1, r), h11 = g.at(c + 1, r + 1),
               h01 = g.at(c, r + 1);
  // the mesh splits each cell along its (c, r)-(c + 1, r + 1) diagonal (terrain_mesh.cpp)
  return float(fx >= fy ? h00 + fx * (h10 - h00) + fy * (h11 - h10)
                        : h00 + fy * (h01 - h00) + fx * (h11 - h01));
}

void MarkerRenderer::setObjectives(const std::vector<ObjectiveSnapshot>& objectives) {
  ground_vertices_.clear();
  upright_.clear();
  xray_.clear();
  for (const ObjectiveSnapshot& o : objectives) {
    if (o.zone) addZone(o);
    // a goal about a prop (tow, carry, break) points at it until it is done
    if (o.target.valid() && !o.done() && !o.limit && o.target_position.allFinite())
      addChevron(o.target_position, stateRgba(o.state));
  }
  all_.clear();
  all_.insert(all_.end(), xray_.begin(), xray_.end());
  all_.insert(all_.end(), ground_vertices_.begin(), ground_vertices_.end());
  all_.insert(all_.end(), upright_.begin(), upright_.end());
  xray_count_ = GLsizei(xray_.size());
  ground_count_ = GLsizei(ground_vertices_.size());
  upright_count_ = GLsizei(upright_.size());
  if (all_.empty() || !vbo_) return;
  // respecifying orphans the last frame's storage, which its queued draws keep using
  glNamedBufferData(vbo_, GLsizeiptr(all_.size() * sizeof(Vertex)), all_.data(), GL_STREAM_DRAW);
}

// A lane is its two edges and a dashed centre line; any other zone a ribbon round its outline
// over a faint fill. A no-go zone is red, its ribbon striped white and its fill hatched.
void MarkerRenderer::addZone(const ObjectiveSnapshot& objective) {
  const ZoneSnapshot& zone = *objective.zone;
  const uint32_t rgba = zone.no_go ? kNoGoZoneRgba : stateRgba(objective.state);
  const uint32_t stripe = zone.no_go ? kNoGoStripeRgba : rgba;
  const float period = zone.no_go ? kStripe : 0.0f;
  const std::vector<Eigen::Vector2d>& outline = zone.outline;
  const size_t half = outline.size() / 2;
  if (zone.lane && half >= 2 && outline.size() % 2 == 0) {
    // outline: out along the left edge, back along the right (Region::outline)
    const std::vector<Eigen::Vector2d> left(outline.begin(), outline.begin() + long(half));
    const std::vector<Eigen::Vector2d> right(outline.begin() + long(half), outline.end());
    std::vector<Eigen::Vector2d> centre;
    for (size_t i = 0; i < half; ++i)
      centre.push_back(0.5 * (left[i] + outline[outline.size() - 1 - i]));
    addRibbon(left, false, kRibbonHalf, rgba, stripe, period);
    addRibbon(right, false, kRibbonHalf, rgba, stripe, period);
    addRibbon(centre, false, kLaneCentreHalf, rgba, 0u, kStripe);
  } else if (outline.size() >= 3) {
    addFill(outline, rgba, zone.no_go);
    addRibbon(outline, true, kRibbonHalf, rgba, stripe, period);
  }
  if (zone.anchor.allFinite()) addBeacon(zone.anchor, rgba);
}

// Quads of at most kSample along the line, each vertex on the ground. With a period, pieces
// alternate between `rgba` and `odd_rgba` (fully transparent: a gap, so the line is dashed).
void MarkerRenderer::addRibbon(const std::vector<Eigen::Vector2d>& line_in, bool closed,
                               float half_width, uint32_t rgba, uint32_t odd_rgba, float period) {
  constexpr float kAlpha = 0.85f;
  const std::vector<Eigen::Vector2d> line = cleaned(line_in, closed);
  if (line.size() < 2) return;
  const std::vector<Eigen::Vector2d> offset = edgeOffsets(line, closed, half_width);
  const size_t segments = closed ? line.size() : line.size() - 1;
  double along = 0;  // length so far, for the stripes
  for (size_t s = 0; s < segments; ++s) {
    const size_t i = s, j = (s + 1) % line.size();
    const double length = (line[j] - line[i]).norm();
    const int pieces = std::max(1, int(std::ceil(length / kSample)));
    auto edge = [&](double t, double side) {
      const Eigen::Vector2d p =
          (1 - t) * (line[i] + side * offset[i]) + t * (line[j] + side * offset[j]);
      return Eigen::Vector3f(float(p.x()), float(p.y()), groundAt(p.x(), p.y()));
    };
    for (int k = 0; k < pieces; ++k) {
      const double t0 = double(k) / pieces, t1 = double(k + 1) / pieces;
      const double middle = along + 0.5 * (t0 + t1) * length;
      const bool odd = period > 0 && int(std::floor(middle / period)) % 2 == 1;
      const uint32_t c = odd ? odd_rgba : rgba;
      if (c == 0u) continue;
      const Eigen::Vector3f a = edge(t0, 1), b = edge(t0, -1), d = edge(t1, 1), e = edge(t1, -1);
      for (const Eigen::Vector3f* q : {&a, &b, &e, &a, &e, &d})
        ground_vertices_.push_back(vertex(q->x(), q->y(), q->z(), 0, c, kAlpha));
    }
    along += length;
  }
}

// A fan from the middle of a small convex zone, in rings about a metre apart so it lies on the
// ground; brighter at the rim, so the zone reads as an area without hiding the ground in it.
void MarkerRenderer::addFill(const std::vector<Eigen::Vector2d>& ring_in, uint32_t rgba,
                             bool hatch) {
  const std::vector<Eigen::Vector2d> corners = cleaned(ring_in, true);
  if (corners.size() < 3) return;
  const double area = std::abs(convexArea2(corners)) * 0.5;
  if (area <= 1e-3 || area > kMaxFillArea) return;
  std::vector<Eigen::Vector2d> ring;  // the outline in pieces of at most a metre
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d &a = corners[i], &b = corners[(i + 1) % corners.size()];
    const int pieces = std::max(1, int(std::ceil((b - a).norm())));
    for (int k = 0; k < pieces; ++k) ring.push_back(a + (b - a) * (double(k) / pieces));
  }
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : corners) centre += p;
  centre /= double(corners.size());
  double reach = 0;
  for (const Eigen::Vector2d& p : ring) reach = std::max(reach, (p - centre).norm());
  const int bands = std::clamp(int(std::ceil(reach)), 1, 12);
  const float rim = hatch ? 0.45f : 0.3f, middle = hatch ? 0.25f : 0.08f;
  auto at = [&](const Eigen::Vector2d& p, int band) {
    const double t = double(band) / bands;
    const Eigen::Vector2d q = centre + t * (p - centre);
    return vertex(float(q.x()), float(q.y()), groundAt(q.x(), q.y()), 0, rgba,
                  middle + (rim - middle) * float(t), hatch);
  };
  for (size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d &p = ring[i], &q = ring[(i + 1) % ring.size()];
    for (int b = 0; b < bands; ++b) {
      const Vertex p0 = at(p, b), q0 = at(q, b), p1 = at(p, b + 1), q1 = at(q, b + 1);
      ground_vertices_.insert(ground_vertices_.end(), {p0, p1, q1});
      if (b > 0) ground_vertices_.insert(ground_vertices_.end(), {p0, q1, q0});
    }
  }
}

// A thin column turned to the camera, soft at its sides, brightest at its foot and gone at
// 9 m, tall enough to stand over walls; its top also goes into the x-ray pass, faintly, so it
// shows through what stands in front of it.
void MarkerRenderer::addBeacon(const Eigen::Vector2d& at, uint32_t rgba) {
  struct Level {
    float height, alpha, xray;
  };
  static constexpr Level kLevels[] = {
      {0.0f, 0.75f, 0.0f}, {1.0f, 0.6f, 0.0f}, {3.0f, 0.32f, 0.3f}, {9.0f, 0.0f, 0.0f}};
  const float x = float(at.x()), y = float(at.y()), z = groundAt(at.x(), at.y());
  for (size_t k = 0; k + 1 < std::size(kLevels); ++k) {
    const Level &lo = kLevels[k], &hi = kLevels[k + 1];
    for (float side : {-kBeaconHalf, kBeaconHalf}) {
      const Vertex a = vertex(x, y, z + lo.height, 0, rgba, lo.alpha),
                   b = vertex(x, y, z + lo.height, side, rgba, 0),
                   c = vertex(x, y, z + hi.height, side, rgba, 0),
                   d = vertex(x, y, z + hi.height, 0, rgba, hi.alpha);
      upright_.insert(upright_.end(), {a, b, c, a, c, d});
      if (lo.xray <= 0 && hi.xray <= 0) continue;
      Vertex xa = a, xd = d;
      xa.rgba[3] = uint8_t(std::lround(lo.xray * 255.0f));
      xd.rgba[3] = uint8_t(std::lround(hi.xray * 255.0f));
      xray_.insert(xray_.end(), {xa, b, c, xa, c, xd});
    }
  }
}

// A downward-pointing triangle above the target, turned to the camera, with a dark rim so a
// pale one still reads against the sky; faintly in the x-ray pass too.
void MarkerRenderer::addChevron(const Vec3& above, uint32_t rgba) {
  const float x = float(above.x()), y = float(above.y()), z = float(above.z()) + kChevronTip;
  auto triangle = [&](float grow, uint32_t c, float alpha) {
    const float half = 0.38f + grow, top = 0.62f + grow;
    return std::array<Vertex, 3>{vertex(x, y, z + top, -half, c, alpha),
                                 vertex(x, y, z - 1.3f * grow, 0, c, alpha),
                                 vertex(x, y, z + top, half, c, alpha)};
  };
  const auto rim = triangle(0.07f, 0xff000000u, 0.5f), face = triangle(0.0f, rgba, 0.95f);
  upright_.insert(upright_.end(), rim.begin(), rim.end());
  upright_.insert(upright_.end(), face.begin(), face.end());
  const auto ghost = triangle(0.0f, rgba, 0.3f);
  xray_.insert(xray_.end(), ghost.begin(), ghost.end());
}

void MarkerRenderer::draw(const ViewCamera& camera, float pixel_error,
                          DrawCounters& counters) const {
  if (all_.empty() || !program_) return;
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);  // ribbons and billboards are seen from both sides
  glEnable(GL_BLEND);
  // straight alpha; the target's alpha stays as the opaque scene left it
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(program_);
  glUniformMatrix4fv(view_proj_loc_, 1, GL_FALSE, camera.view_proj.data());
  glUniform3fv(eye_loc_, 1, camera.eye.data());
  // a chunk's level keeps its height error under pixel_error at its nearest point, so under
  // pixel_error / pixels_per_radian per metre at any point of it
  glUniform2f(lift_loc_, kLift, 1.25f * pixel_error / std::max(camera.pixels_per_radian, 1.0f));
  glBindVertexArray(vao_);
  if (xray_count_ > 0) {
    glDepthFunc(GL_LESS);  // passes everywhere but the kept slots' depth 0
    glUniform1i(xray_loc_, 1);
    glDrawArrays(GL_TRIANGLES, 0, xray_count_);
    counters.draw_calls += 1;
    counters.triangles += xray_count_ / 3;
  }
  const GLsizei rest = ground_count_ + upright_count_;
  if (rest == 0) return;
  glUniform1i(xray_loc_, 0);
  glDepthFunc(GL_LEQUAL);
  glDrawArrays(GL_TRIANGLES, xray_count_, rest);
  counters.draw_calls += 1;
  counters.triangles += rest / 3;
}

}  // namespace rcvsim::render
