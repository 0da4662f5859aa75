// Models from glTF files through assimp, converted back from glTF's Y-up to the sim frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// One named node's geometry, in the model frame (x forward, y left, z up), node transform baked.
struct ModelPart {
  std::string name;                        ///< node name, e.g. "hull", "track_left", "wheel_left_0"
  Vec3 origin = Vec3::Zero();              ///< the node's origin in the model frame (wheel centres)
  std::vector<Eigen::Vector3f> positions;  ///< vertex positions (m)
  std::vector<Eigen::Vector3f> normals;    ///< unit normals, one per position
  std::vector<float> belt_u;      ///< first texture coordinate u (m along a track belt), or empty
  std::vector<uint32_t> indices;  ///< triangles
  Eigen::Vector4f color{0.6f, 0.6f, 0.6f, 1.0f};  ///< base colour of the part's material
};

/// A loaded model: its parts in file order.
struct ModelData {
  std::vector<ModelPart> parts;  ///< every node that has meshes
  /// Total triangles over all parts.
  size_t triangleCount() const;
};

/// Loads a .gltf/.glb; a missing, truncated or mesh-less file gives an error naming it.
Result<ModelData> loadModel(const std::string& path);

}  // namespace rcvsim
