#include "vegetation_renderer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "rcvsim/core/log.h"
#include "rcvsim/render/model.h"
#include "scene_batch.h"

namespace rcvsim::render {

namespace {

struct KindLook {
  const char* model;         // file in the assets folder
  float size[3];             // stand-in box when the model is missing (m)
  uint8_t rgb[3];            // stand-in colour
  float sway;                // give at the top per m/s of wind (m)
  float reach, reach_small;  // draw distance in the main view and in small windows (m); 0: far
  float cell;                // culling cell (m): small for the many short-range kinds
  float thin, thin_small;    // distance past which it thins out (m), main view and small; 0: never
  bool double_sided;
};

// grass, bushes, trees, rocks. llvmpipe pays for every triangle it bins (about 50 ns), so only
// the trees, the landmarks, are drawn out to the far plane; the rest within a few tens of
// metres, small ones shrinking into the ground towards that distance rather than popping
// (measured: 100 bushes drawn out to 90 m added 1.5 ms to the 1280x720 main view; grass at 60
// tufts per 100 m^2 in 16 m cells out to 28 m sent 50 000 triangles and cost about 8 ms, in 4 m
// cells out to 24 m about half that)
const KindLook kLooks[kPlantKinds] = {
    {"grass.gltf", {0.2f, 0.2f, 0.4f}, {60, 110, 30}, 0.04f, 24.0f, 10.0f, 4.0f, 9.0f, 4.0f, true},
    {"bush.gltf", {1.3f, 1.1f, 0.8f}, {40, 90, 30}, 0.04f, 45.0f, 20.0f, 8.0f, 0.0f, 0.0f, false},
    {"tree.gltf", {3.0f, 3.0f, 6.0f}, {25, 70, 30}, 0.10f, 0.0f, 0.0f, 16.0f, 0.0f, 0.0f, false},
    {"rock.gltf",
     {1.1f, 0.9f, 0.7f},
     {110, 105, 95},
     0.0f,
     60.0f,
     30.0f,
     16.0f,
     0.0f,
     0.0f,
     false}};

// how much larger a kind's far survivors grow when it thins out with distance (shaders.h)
constexpr float kThinGrowth = 1.6f;

std::vector<ModelPart> kindParts(PlantKind kind, const std::string& assets_dir) {
  const KindLook& look = kLooks[int(kind)];
  if (!assets_dir.empty()) {
    const std::string path = (std::filesystem::path(assets_dir) / look.model).string();
    auto model = loadModel(path);
    if (model) return std::move(model.value().parts);
    logWarning("plant model " + path + " not loaded, drawing a box: " + model.describeErrors());
  }
  ModelPart box = makeCube();
  for (Eigen::Vector3f& p : box.positions)
    p = (p + Eigen::Vector3f(0, 0, 0.5f)).cwiseProduct(Eigen::Vector3f(look.size));
  box.color = {look.rgb[0] / 255.0f, look.rgb[1] / 255.0f, look.rgb[2] / 255.0f, 1.0f};
  return {box};
}

// two numbers in 0..1 per plant: its shade (a stand of one model should not look cloned) and
// its rank in the thinning with distance
std::pair<float, float> shadeAndRank(size_t index) {
  uint32_t h = uint32_t(index) * 2654435761u;
  h ^= h >> 16;
  h *= 0x45d9f3bu;
  h ^= h >> 16;
  return {float(h & 0xffff) / 65535.0f, float(h >> 16) / 65536.0f};
}

}  // namespace

VegetationRenderer::VegetationRenderer(const std::vector<Plant>& plants,
                                       const std::string& assets_dir, GLuint program,
                                       double wind_speed)
    : program_(program) {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (int k = 0; k < kPlantKinds; ++k) {
    const auto kind = static_cast<PlantKind>(k);
    const bool used = std::any_of(plants.begin(), plants.end(),
                                  [kind](const Plant& p) { return p.kind == kind; });
    if (used) addMesh(kind, assets_dir, vertices, indices);  // no model load for an absent kind
  }
  upload(vertices, indices, placeInstances(plants, wind_speed));
}

// one kind's shared mesh, appended to the vertex and index buffers
void VegetationRenderer::addMesh(PlantKind kind, const std::string& assets_dir,
                                 std::vector<Vertex>& vertices, std::vector<uint32_t>& indices) {
  const int k = int(kind);
  Kind& out = kinds_[k];
  out.base_vertex = GLint(vertices.size());
  out.index_offset = indices.size() * sizeof(uint32_t);
  float top = 0.0f;
  uint32_t base = 0;
  for (const ModelPart& part : kindParts(kind, assets_dir)) {
    for (size_t v = 0; v < part.positions.size(); ++v) {
      const Eigen::Vector3f& p = part.positions[v];
      // thin double-sided blades are lit as the ground they stand on, from either side
      const Eigen::Vector3f n = kLooks[k].double_sided ? Eigen::Vector3f::UnitZ() : part.normals[v];
      Vertex vertex{{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {}, 0.0f};
      for (int c = 0; c < 3; ++c)
        vertex.rgba[c] = uint8_t(std::clamp(part.color[c], 0.0f, 1.0f) * 255.0f + 0.5f);
      vertex.rgba[3] = 255;
      vertices.push_back(vertex);
      top = std::max(top, p.z());
      out.radius = std::max(out.radius, p.head<2>().norm());
    }
    for (uint32_t i : part.indices) indices.push_back(base + i);
    base += uint32_t(part.positions.size());
  }
  out.index_count = GLsizei(indices.size() - out.index_offset / sizeof(uint32_t));
  out.height = std::max(top, 0.05f);
}

// instances by kind, then by ground cell, so each visible run of cells is one draw
std::vector<VegetationRenderer::Instance> VegetationRenderer::placeInstances(
    const std::vector<Plant>& plants, double wind_speed) {
  std::vector<Instance> instances;
  for (int k = 0; k < kPlantKinds; ++k) {
    std::map<std::pair<int, int>, std::vector<size_t>> by_cell;
    for (size_t i = 0; i < plants.size(); ++i)
      if (int(plants[i].kind) == k)
        by_cell[{int(std::floor(plants[i].position.y() / kLooks[k].cell)),
                 int(std::floor(plants[i].position.x() / kLooks[k].cell))}]
            .push_back(i);
    Kind& out = kinds_[k];
    // a box that holds each plant however it turns and however far the wind bends it
    const float sway = kLooks[k].sway * float(wind_speed);
    const float grow = kLooks[k].thin > 0 || kLooks[k].thin_small > 0 ? kThinGrowth : 1.0f;
    for (const auto& [cell_key, members] : by_cell) {
      Cell cell;
      cell.first = GLuint(instances.size());
      for (size_t i : members) {
        const Plant& p = plants[i];
        const Eigen::Vector3f foot = p.position.cast<float>();
        const float s = float(p.scale);
        const auto [shade, rank] = shadeAndRank(i);
        instances.push_back(
            {{foot.x(), foot.y(), foot.z(), float(p.yaw)}, {s, 0.85f + 0.25f * shade, rank}});
        const float r = (out.radius * s + sway) * grow;
        cell.bounds.extend(foot - Eigen::Vector3f(r, r, 0.1f));
        cell.bounds.extend(foot + Eigen::Vector3f(r, r, out.height * s * grow));
      }
      cell.count = GLsizei(members.size());
      out.cells.push_back(cell);
    }
  }
  return instances;
}

void VegetationRenderer::upload(const std::vector<Vertex>& vertices,
                                const std::vector<uint32_t>& indices,
                                const std::vector<Instance>& instances) {
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &vbo_);
  glCreateBuffers(1, &ibo_);
  glCreateBuffers(1, &instance_vbo_);
  glNamedBufferStorage(vbo_, GLsizeiptr(std::max<size_t>(1, vertices.size()) * sizeof(Vertex)),
                       vertices.empty() ? nullptr : vertices.data(), 0);
  glNamedBufferStorage(ibo_, GLsizeiptr(std::max<size_t>(1, indices.size()) * sizeof(uint32_t)),
                       indices.empty() ? nullptr : indices.data(), 0);
  glNamedBufferStorage(instance_vbo_,
                       GLsizeiptr(std::max<size_t>(1, instances.size()) * sizeof(Instance)),
                       instances.empty() ? nullptr : instances.data(), 0);
  bindVertexLayout(vao_, vbo_, ibo_);
  glVertexArrayVertexBuffer(vao_, 1, instance_vbo_, 0, sizeof(Instance));
  glVertexArrayBindingDivisor(vao_, 1, 1);
  for (GLuint a : {4u, 5u}) {
    glEnableVertexArrayAttrib(vao_, a);
    glVertexArrayAttribFormat(vao_, a, a == 4 ? 4 : 3, GL_FLOAT, GL_FALSE,
                              a == 4 ? offsetof(Instance, place) : offsetof(Instance, shape));
    glVertexArrayAttribBinding(vao_, a, 1);
  }
  sway_ = glGetUniformLocation(program_, "u_sway");
  height_ = glGetUniformLocation(program_, "u_height");
  fade_ = glGetUniformLocation(program_, "u_fade");
  thin_ = glGetUniformLocation(program_, "u_thin");
  glProgramUniform1f(program_, glGetUniformLocation(program_, "u_thin_growth"), kThinGrowth);
}

VegetationRenderer::~VegetationRenderer() {
  glDeleteVertexArrays(1, &vao_);
  for (GLuint b : {vbo_, ibo_, instance_vbo_}) glDeleteBuffers(1, &b);
}

void VegetationRenderer::draw(const ViewCamera& view, bool small, DrawCounters& counters) const {
  glBindVertexArray(vao_);
  for (int k = 0; k < kPlantKinds; ++k) {
    const Kind& kind = kinds_[k];
    if (kind.cells.empty()) continue;
    const KindLook& look = kLooks[k];
    const float reach = small ? look.reach_small : look.reach;
    glUniform1f(sway_, look.sway);
    glUniform1f(height_, kind.height);
    glUniform1f(fade_, reach);
    glUniform1f(thin_, small ? look.thin_small : look.thin);
    if (look.double_sided) glDisable(GL_CULL_FACE);
    auto submit = [&](GLuint first, GLsizei count) {
      if (count == 0) return;
      glDrawElementsInstancedBaseVertexBaseInstance(
          GL_TRIANGLES, kind.index_count, GL_UNSIGNED_INT,
          reinterpret_cast<const void*>(kind.index_offset), count, kind.base_vertex, first);
      counters.draw_calls += 1;
      counters.triangles += int64_t(kind.index_count / 3) * count;
    };
    // consecutive visible cells are consecutive instances: one draw per run
    GLuint run_first = 0;
    GLsizei run_count = 0;
    for (const Cell& cell : kind.cells) {
      const bool visible =
          view.sees(cell.bounds) && (reach <= 0.0f || cell.bounds.distance(view.eye) < reach);
      if (visible && run_count > 0 && run_first + GLuint(run_count) == cell.first) {
        run_count += cell.count;
        continue;
      }
      submit(run_first, run_count);
      run_first = cell.first;
      run_count = visible ? cell.count : 0;
    }
    submit(run_first, run_count);
    if (look.double_sided) glEnable(GL_CULL_FACE);
  }
}

}  // namespace rcvsim::render
