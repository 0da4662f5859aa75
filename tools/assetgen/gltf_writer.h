// Minimal glTF 2.0 writer: one .gltf JSON file with its buffer embedded as a base64 data URI.
// Models are described in the simulator frame (x forward, y left, z up); the writer converts
// every position, normal, translation and rotation to glTF's Y-up frame as gltf = (x, z, -y).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry.h"

namespace rcvsim::assetgen {

struct Material {
  std::string name;
  std::array<double, 4> color = {0.8, 0.8, 0.8, 1.0};  ///< linear RGBA baseColorFactor
  double metallic = 0.0;
  double roughness = 0.8;
  bool blend = false;         ///< alphaMode BLEND
  bool double_sided = false;  ///< doubleSided
};

struct Mesh {
  std::string name;
  std::vector<Prim> prims;
};

struct Node {
  std::string name;
  int mesh = -1;                                  ///< index into Model::meshes, -1 for none
  V3 translation;                                 ///< simulator frame, relative to the parent
  std::array<double, 4> rotation = {0, 0, 0, 1};  ///< quaternion (x, y, z, w), simulator frame
  std::vector<int> children;
  std::string extras;  ///< optional JSON object text written as the node's "extras"
};

struct Model {
  std::string name;  ///< file stem; also the root node's name
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<int> roots;

  int addMaterial(const Material& m);
  /// Adds a mesh and returns its index.
  int addMesh(Mesh m);
  /// Adds a node under `parent` (-1: a scene root) and returns its index.
  int addNode(const std::string& name, int mesh, V3 translation, int parent,
              std::array<double, 4> rotation = {0, 0, 0, 1});
  /// Index of the node called `name`, -1 if none.
  int findNode(const std::string& name) const;

  std::size_t vertexCount() const;
  std::size_t triangleCount() const;
  /// Counts as drawn: every node's mesh counted once per node that uses it.
  std::size_t drawnVertexCount() const;
  std::size_t drawnTriangleCount() const;
};

/// Standard base64 (RFC 4648) with padding.
std::string base64(const std::vector<unsigned char>& data);

/// The complete .gltf text of `model`. Deterministic: the same model gives the same bytes.
std::string toGltf(const Model& model);

}  // namespace rcvsim::assetgen
