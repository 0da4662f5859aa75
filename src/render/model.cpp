#include "rcvsim/render/model.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

namespace rcvsim {

size_t ModelData::triangleCount() const {
  size_t n = 0;
  for (const ModelPart& p : parts) n += p.indices.size() / 3;
  return n;
}

namespace {

// The assets are authored in the sim frame and stored Y-up as glTF (x, z, -y).
Eigen::Vector3f fromGltf(const aiVector3D& v) {
  return {v.x, -v.z, v.y};
}

Eigen::Vector4f materialColor(const aiMaterial* material) {
  aiColor4D c(0.6f, 0.6f, 0.6f, 1.0f);
  if (material && material->Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS)
    material->Get(AI_MATKEY_COLOR_DIFFUSE, c);
  // glTF colours are linear; the framebuffer is not sRGB, so encode for display here
  auto encode = [](float v) { return std::pow(std::clamp(v, 0.0f, 1.0f), 1.0f / 2.2f); };
  return {encode(c.r), encode(c.g), encode(c.b), 1.0f};
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent_transform,
             const std::string& parent_name, ModelData& out) {
  const aiMatrix4x4 transform = parent_transform * node->mTransformation;
  const std::string name = node->mName.length ? node->mName.C_Str() : parent_name;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    ModelPart part;
    part.name = name;
    part.origin = fromGltf(transform * aiVector3D(0, 0, 0)).cast<double>();
    part.color = materialColor(scene->mMaterials[mesh->mMaterialIndex]);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      part.positions.push_back(fromGltf(transform * mesh->mVertices[v]));
      part.normals.push_back(fromGltf(normal_matrix * mesh->mNormals[v]).normalized());
      if (mesh->HasTextureCoords(0)) part.belt_u.push_back(mesh->mTextureCoords[0][v].x);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        part.indices.insert(part.indices.end(), mesh->mFaces[f].mIndices,
                            mesh->mFaces[f].mIndices + 3);
    out.parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], transform, name, out);
}

}  // namespace

Result<ModelData> loadModel(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return Error{path, 0, 0, "", "model file not found"};
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenNormals |
                                                     aiProcess_JoinIdenticalVertices |
                                                     aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    return Error{path, 0, 0, "", std::string("cannot load model: ") + importer.GetErrorString()};
  ModelData model;
  collect(scene, scene->mRootNode, aiMatrix4x4(), "", model);
  if (model.triangleCount() == 0) return Error{path, 0, 0, "", "model has no triangles"};
  return model;
}

}  // namespace rcvsim
