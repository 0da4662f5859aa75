#include "terrain_mesh.h"

#include <algorithm>
#include <cmath>

namespace rcvsim::render {

namespace {

constexpr int kSide = TerrainMesh::kChunkQuads + 1;  // vertices per chunk edge
constexpr int kGridVertices = kSide * kSide;
constexpr int kChunkVertices = kGridVertices + 4 * kSide;  // grid, then 4 skirt rows

// Skirt vertex rows after the grid: south (row 0), north, west (column 0), east.
enum Edge { kSouth, kNorth, kWest, kEast };
uint32_t gridIndex(int i, int j) {
  return uint32_t(j * kSide + i);
}
uint32_t skirtIndex(Edge e, int k) {
  return uint32_t(kGridVertices + e * kSide + k);
}

// Triangles of one level: the grid at `step`, then the skirts, wound to face outwards.
std::vector<uint32_t> levelIndices(int step) {
  std::vector<uint32_t> out;
  const int q = TerrainMesh::kChunkQuads;
  for (int j = 0; j < q; j += step)
    for (int i = 0; i < q; i += step) {
      const uint32_t a = gridIndex(i, j), b = gridIndex(i + step, j);
      const uint32_t c = gridIndex(i + step, j + step), d = gridIndex(i, j + step);
      out.insert(out.end(), {a, b, c, a, c, d});
    }
  auto quad = [&](uint32_t top0, uint32_t top1, uint32_t low0, uint32_t low1) {
    out.insert(out.end(), {low0, low1, top1, low0, top1, top0});
  };
  for (int k = 0; k < q; k += step) {
    quad(gridIndex(k, 0), gridIndex(k + step, 0), skirtIndex(kSouth, k),
         skirtIndex(kSouth, k + step));
    quad(gridIndex(k + step, q), gridIndex(k, q), skirtIndex(kNorth, k + step),
         skirtIndex(kNorth, k));
    quad(gridIndex(0, k + step), gridIndex(0, k), skirtIndex(kWest, k + step),
         skirtIndex(kWest, k));
    quad(gridIndex(q, k), gridIndex(q, k + step), skirtIndex(kEast, k),
         skirtIndex(kEast, k + step));
  }
  return out;
}

}  // namespace

namespace {

// one chunk's grid over the heightfield; columns and rows past the edge repeat the last one,
// so the extra triangles are degenerate
struct ChunkGrid {
  const Heightfield& terrain;
  int cx, cy;  // which chunk

  float height(int c, int r) const {
    return float(
        terrain.at(std::clamp(c, 0, terrain.columns - 1), std::clamp(r, 0, terrain.rows - 1)));
  }
  int column(int i) const {
    return std::min(cx * TerrainMesh::kChunkQuads + i, terrain.columns - 1);
  }
  int row(int j) const { return std::min(cy * TerrainMesh::kChunkQuads + j, terrain.rows - 1); }

  // the largest height error of drawing the chunk at each level of detail (every level at
  // least as coarse as the one before)
  void levelErrors(std::array<float, TerrainMesh::kLevels>& error) const {
    const int q = TerrainMesh::kChunkQuads;
    for (int level = 0; level < TerrainMesh::kLevels; ++level) {
      const int step = 1 << level;
      float err = level > 0 ? error[level - 1] : 0.0f;
      for (int j = 0; j <= q; ++j)
        for (int i = 0; i <= q; ++i) {
          const int i0 = std::min(i / step * step, q - step),
                    j0 = std::min(j / step * step, q - step);
          const float fx = float(i - i0) / step, fy = float(j - j0) / step;
          const float h00 = height(column(i0), row(j0));
          const float h10 = height(column(i0 + step), row(j0));
          const float h11 = height(column(i0 + step), row(j0 + step));
          const float h01 = height(column(i0), row(j0 + step));
          const float coarse = fx >= fy ? h00 + fx * (h10 - h00) + fy * (h11 - h10)
                                        : h00 + fy * (h01 - h00) + fx * (h11 - h01);
          err = std::max(err, std::abs(coarse - height(column(i), row(j))));
        }
      error[level] = err;
    }
  }

  // the grid's vertices coloured by the surface layers, then the skirts hanging below the edges
  void appendVertices(const std::vector<SurfaceLayer>& surfaces, float skirt, Box3& bounds,
                      std::vector<Vertex>& out) const {
    const int q = TerrainMesh::kChunkQuads;
    const float spacing = float(terrain.spacing);
    const size_t first = out.size();
    for (int j = 0; j <= q; ++j)
      for (int i = 0; i <= q; ++i) {
        const int c = column(i), r = row(j);
        const float x = float(terrain.minX()) + c * spacing;
        const float y = float(terrain.minY()) + r * spacing;
        const float z = height(c, r);
        const Eigen::Vector3f n =
            Eigen::Vector3f(height(c - 1, r) - height(c + 1, r),
                            height(c, r - 1) - height(c, r + 1), 2.0f * spacing)
                .normalized();
        const Eigen::Vector3f color = groundColour(surfaces, x, y, n.z()).cast<float>();
        out.push_back({{x, y, z},
                       {n.x(), n.y(), n.z()},
                       {uint8_t(std::min(255.0f, color.x() * 255)),
                        uint8_t(std::min(255.0f, color.y() * 255)),
                        uint8_t(std::min(255.0f, color.z() * 255)), 255},
                       0.0f});
        bounds.extend({x, y, z});
        bounds.extend({x, y, z - skirt});
      }
    for (int e = 0; e < 4; ++e)
      for (int k = 0; k <= q; ++k) {
        const int i = e == kWest ? 0 : e == kEast ? q : k;
        const int j = e == kSouth ? 0 : e == kNorth ? q : k;
        Vertex v = out[first + gridIndex(i, j)];
        v.position[2] -= skirt;
        out.push_back(v);
      }
  }
};

}  // namespace

TerrainMesh::TerrainMesh(const Heightfield& terrain, const std::vector<SurfaceLayer>& surfaces) {
  const int chunks_x = std::max(1, (terrain.columns - 2) / kChunkQuads + 1);
  const int chunks_y = std::max(1, (terrain.rows - 2) / kChunkQuads + 1);
  std::vector<Vertex> vertices;
  vertices.reserve(size_t(chunks_x) * chunks_y * kChunkVertices);
  for (int cy = 0; cy < chunks_y; ++cy)
    for (int cx = 0; cx < chunks_x; ++cx) {
      const ChunkGrid grid{terrain, cx, cy};
      Chunk chunk;
      chunk.base_vertex = GLint(vertices.size());
      grid.levelErrors(chunk.error);
      grid.appendVertices(surfaces, chunk.error[kLevels - 1] + 0.05f, chunk.bounds, vertices);
      chunks_.push_back(chunk);
    }

  std::vector<uint32_t> indices;
  for (int level = 0; level < kLevels; ++level) {
    const std::vector<uint32_t> li = levelIndices(1 << level);
    level_offset_[level] = indices.size() * sizeof(uint32_t);
    level_count_[level] = GLsizei(li.size());
    indices.insert(indices.end(), li.begin(), li.end());
  }
  glCreateBuffers(1, &vbo_);
  glNamedBufferStorage(vbo_, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
  glCreateBuffers(1, &ibo_);
  glNamedBufferStorage(ibo_, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), 0);
  glCreateVertexArrays(1, &vao_);
  bindVertexLayout(vao_, vbo_, ibo_);
}

TerrainMesh::~TerrainMesh() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ibo_);
}

void TerrainMesh::draw(const ViewCamera& view, float pixel_error, DrawCounters& counters) const {
  struct Pick {
    float distance;
    int chunk;
  };
  std::array<std::vector<Pick>, kLevels> picks;
  for (size_t c = 0; c < chunks_.size(); ++c) {
    const Chunk& chunk = chunks_[c];
    if (!view.sees(chunk.bounds)) continue;
    const float distance = std::max(chunk.bounds.distance(view.eye), 0.5f);
    int level = kLevels - 1;
    while (level > 0 && chunk.error[level] * view.pixels_per_radian / distance > pixel_error)
      --level;
    picks[level].push_back({distance, int(c)});
  }
  glBindVertexArray(vao_);
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  std::vector<GLint> bases;
  for (int level = 0; level < kLevels; ++level) {
    if (picks[level].empty()) continue;
    // near first, so later fragments fail the depth test before shading
    std::sort(picks[level].begin(), picks[level].end(),
              [](const Pick& a, const Pick& b) { return a.distance < b.distance; });
    counts.assign(picks[level].size(), level_count_[level]);
    offsets.assign(picks[level].size(), reinterpret_cast<const void*>(level_offset_[level]));
    bases.clear();
    for (const Pick& p : picks[level]) bases.push_back(chunks_[p.chunk].base_vertex);
    glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                  GLsizei(counts.size()), bases.data());
    counters.draw_calls += 1;
    counters.triangles += int64_t(level_count_[level] / 3) * int64_t(picks[level].size());
  }
}

float nearestSampleHeight(const Heightfield& terrain, double x, double y) {
  const int c = int(std::lround((x - terrain.minX()) / terrain.spacing));
  const int r = int(std::lround((y - terrain.minY()) / terrain.spacing));
  return float(
      terrain.at(std::clamp(c, 0, terrain.columns - 1), std::clamp(r, 0, terrain.rows - 1)));
}

}  // namespace rcvsim::render
