#include "rcvsim/render/model.h"

#include <assimp/BaseImporter.h>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "gltf_check.h"
#include "gltf_json.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"

namespace rcvsim {

size_t ModelData::triangleCount() const {
  size_t n = 0;
  for (const ModelPart& p : parts) n += p.indices.size() / 3;
  return n;
}

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using gltf::CheckedFiles;

// ---- assimp ---------------------------------------------------------------------------------

// A read-only stream over bytes the checks have read.
class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::string_view bytes) : bytes_(bytes) {}
  size_t Read(void* out, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t n = std::min(count, (bytes_.size() - position_) / size);
    if (n) std::memcpy(out, bytes_.data() + position_, n * size);
    position_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const size_t from = origin == aiOrigin_SET   ? 0
                        : origin == aiOrigin_CUR ? position_
                                                 : bytes_.size();
    if (origin == aiOrigin_END ? offset > from : offset > bytes_.size() - from)
      return aiReturn_FAILURE;
    position_ = origin == aiOrigin_END ? from - offset : from + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string_view bytes_;
  size_t position_ = 0;
};

// What assimp may open: only the checked files, as the bytes that were checked.
class CheckedFileSystem : public Assimp::IOSystem {
 public:
  explicit CheckedFileSystem(const CheckedFiles& files) : files_(files) {}
  bool Exists(const char* path) const override { return find(path) != nullptr; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    const std::string* bytes = find(path);
    if (!bytes || !mode || std::string_view(mode).find_first_of("wa+") != std::string_view::npos)
      return nullptr;
    return new BytesStream(*bytes);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  const std::string* find(const char* path) const {
    if (!path) return nullptr;
    std::error_code ec;
    const auto it = files_.find(fs::weakly_canonical(path, ec).string());
    return ec || it == files_.end() ? nullptr : &it->second;
  }

  const CheckedFiles& files_;
};

// Leaves only assimp's glTF 2 importer, so that no other parser guesses at the bytes.
bool keepOnlyGltf2Importer(Assimp::Importer& importer) {
  bool kept = false;
  for (size_t i = importer.GetImporterCount(); i-- > 0;) {
    const aiImporterDesc* info = importer.GetImporterInfo(i);
    if (info && std::string_view(info->mName) == "glTF2 Importer" && !kept) {
      kept = true;
      continue;
    }
    // unregistering hands the importer back to its caller
    std::unique_ptr<Assimp::BaseImporter> other(importer.GetImporter(i));
    if (importer.UnregisterLoader(other.get()) != aiReturn_SUCCESS) other.release();
  }
  return kept && importer.GetImporterCount() == 1;
}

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

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A problem in one of assimp's meshes that the loader would trip over.
std::optional<std::string> meshProblem(const aiScene& scene, const aiMesh* mesh) {
  if (!mesh || mesh->mNumVertices == 0 || !mesh->mVertices || !mesh->mFaces)
    return "has no vertices";
  if ((mesh->mPrimitiveTypes & ~aiPrimitiveType_NGONEncodingFlag) != aiPrimitiveType_TRIANGLE)
    return "is not made of triangles only";
  if (!mesh->mNormals) return "has no normals and none could be made";
  if (mesh->mMaterialIndex >= scene.mNumMaterials || !scene.mMaterials[mesh->mMaterialIndex])
    return "names a material that is not there";
  for (unsigned v = 0; v < mesh->mNumVertices; ++v)
    if (!finite(mesh->mVertices[v])) return "has a position that is not finite";
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3 || !face.mIndices) return "has a face that is not a triangle";
    for (unsigned k = 0; k < 3; ++k)
      if (face.mIndices[k] >= mesh->mNumVertices) return "has an index out of range";
  }
  return std::nullopt;
}

// assimp's scene, checked before the loader reads it
std::optional<Error> sceneProblem(const aiScene* scene, const std::string& path) {
  if (!scene->mRootNode) return Error{path, 0, 0, "", "the model has no root node"};
  if (scene->mNumMeshes && !scene->mMeshes) return Error{path, 0, 0, "", "the meshes are missing"};
  if (scene->mNumMaterials && !scene->mMaterials)
    return Error{path, 0, 0, "", "the materials are missing"};
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    if (std::optional<std::string> problem = meshProblem(*scene, scene->mMeshes[m])) {
      const std::string name = scene->mMeshes[m] ? scene->mMeshes[m]->mName.C_Str() : "";
      return Error{path, 0, 0, "mesh " + quote(name), *problem};
    }
  }
  return std::nullopt;
}

// The part for one mesh under `transform`; false when the transform makes it not finite.
bool addPart(const aiScene& scene, const aiMesh& mesh, const aiMatrix4x4& transform,
             const std::string& name, ModelData& out) {
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  ModelPart part;
  part.name = name;
  const aiVector3D origin = transform * aiVector3D(0, 0, 0);
  part.origin = fromGltf(origin).cast<double>();
  part.color = materialColor(scene.mMaterials[mesh.mMaterialIndex]);
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D position = transform * mesh.mVertices[v];
    if (!finite(position) || !finite(origin)) return false;
    part.positions.push_back(fromGltf(position));
    // a node scaled to nothing has no normal matrix: its triangles have no area anyway
    const Eigen::Vector3f normal = fromGltf(normal_matrix * mesh.mNormals[v]);
    part.normals.push_back(normal.allFinite() ? normal.normalized() : Eigen::Vector3f::Zero());
    if (mesh.HasTextureCoords(0)) part.belt_u.push_back(mesh.mTextureCoords[0][v].x);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    part.indices.insert(part.indices.end(), mesh.mFaces[f].mIndices, mesh.mFaces[f].mIndices + 3);
  out.parts.push_back(std::move(part));
  return true;
}

// Every node's meshes in file order (depth first, with a stack), node transforms baked.
Result<ModelData> collectParts(const aiScene& scene, const std::string& path) {
  struct Pending {
    const aiNode* node;
    aiMatrix4x4 parent_transform;
    std::string parent_name;
    size_t depth;
  };
  std::vector<Pending> pending{{scene.mRootNode, aiMatrix4x4(), "", 1}};
  ModelData model;
  size_t nodes = 0, vertices = 0;
  while (!pending.empty()) {
    const Pending p = std::move(pending.back());
    pending.pop_back();
    // assimp may add one root above the file's own
    if (!p.node || ++nodes > kMaxModelNodes + 1 || p.depth > kMaxModelNodeDepth + 1 ||
        (p.node->mNumChildren && !p.node->mChildren) || (p.node->mNumMeshes && !p.node->mMeshes))
      return Error{path, 0, 0, "", "assimp gave a node tree that is broken or over the limits"};
    const aiMatrix4x4 transform = p.parent_transform * p.node->mTransformation;
    const std::string name = p.node->mName.length ? p.node->mName.C_Str() : p.parent_name;
    for (unsigned m = 0; m < p.node->mNumMeshes; ++m) {
      if (p.node->mMeshes[m] >= scene.mNumMeshes)
        return Error{path, 0, 0, "node " + quote(name), "names a mesh that is not there"};
      const aiMesh& mesh = *scene.mMeshes[p.node->mMeshes[m]];
      vertices += mesh.mNumVertices;
      if (vertices > kMaxModelVertices)
        return Error{
            path, 0, 0, "",
            "the model draws more than " + std::to_string(kMaxModelVertices) + " vertices"};
      if (!addPart(scene, mesh, transform, name, model))
        return Error{path, 0, 0, "node " + quote(name),
                     "its transform makes positions that are not finite"};
    }
    for (unsigned c = p.node->mNumChildren; c-- > 0;)
      pending.push_back({p.node->mChildren[c], transform, name, p.depth + 1});
  }
  return model;
}

// The checks of the file itself; external buffers are read into `files` on the way.
std::optional<Error> checkModelFile(const std::string& path, const fs::path& canonical, bool binary,
                                    std::string_view bytes, CheckedFiles& files) {
  std::optional<size_t> bin_length;
  std::string_view json = bytes;
  if (binary) {
    Result<gltf::GlbChunks> chunks = gltf::splitGlb(bytes, path);
    if (!chunks) return chunks.errors()[0];
    json = chunks->json;
    bin_length = chunks->bin_length;
  }
  Result<Json> root = gltf::parseJson(json, path);
  if (!root) return root.errors()[0];
  std::optional<Error> problem = gltf::checkGltf(path, canonical.parent_path(), root.value(),
                                                 bin_length, kMaxModelBytes - bytes.size(), files);
  if (problem) gltf::locateField(json, *problem);
  return problem;
}

}  // namespace

Result<ModelData> loadModel(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension != ".gltf" && extension != ".glb")
    return Error{path, 0, 0, "", "not a glTF model (the name must end in .gltf or .glb)"};
  Result<std::string> bytes = readFileLimited(path, kMaxModelBytes, "model");
  if (!bytes) return bytes.errors();
  std::error_code ec;
  const fs::path canonical = fs::canonical(path, ec);
  if (ec) return Error{path, 0, 0, "", "cannot resolve the model's path"};
  CheckedFiles files;
  if (std::optional<Error> problem =
          checkModelFile(path, canonical, extension == ".glb", bytes.value(), files))
    return *problem;
  files.emplace(canonical.string(), std::move(bytes.value()));

  Assimp::Importer importer;
  if (!keepOnlyGltf2Importer(importer))
    return Error{path, 0, 0, "", "cannot load model: assimp has no glTF 2 importer"};
  importer.SetIOHandler(new CheckedFileSystem(files));  // the importer owns it
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(canonical.string(), aiProcess_Triangulate | aiProcess_GenNormals |
                                                      aiProcess_JoinIdenticalVertices |
                                                      aiProcess_ValidateDataStructure);
  } catch (const std::exception& e) {
    return Error{path, 0, 0, "", std::string("cannot load model: ") + e.what()};
  }
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return Error{path, 0, 0, "", std::string("cannot load model: ") + importer.GetErrorString()};
  if (std::optional<Error> problem = sceneProblem(scene, path)) return *problem;
  Result<ModelData> model = collectParts(*scene, path);
  if (model && model->triangleCount() == 0) return Error{path, 0, 0, "", "model has no triangles"};
  return model;
}

}  // namespace rcvsim
