#include "gltf_check.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "gltf_elements.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/render/model.h"

namespace rcvsim::gltf {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct AccessorShape {
  uint64_t count = 0;
  uint64_t component_type = 0;
  std::string type;
};

struct BufferViewShape {
  uint64_t length = 0;
  uint64_t stride = 0;  // 0: packed
};

// The checks of a glTF file's JSON against what assimp and the loader can take safely. The first
// problem is kept, with the element it is in; the external buffers are read, within the budget.
class GltfCheck : ElementChecks {
 public:
  GltfCheck(const std::string& path, const fs::path& folder, const Json& root,
            std::optional<size_t> glb_bin_length, size_t budget, CheckedFiles& files)
      : ElementChecks(path, root),
        folder_(folder),
        glb_bin_length_(glb_bin_length),
        budget_(budget),
        files_(files) {}

  std::optional<Error> run() {
    const bool ok = checkAsset() && checkTopLevel() && checkMeshCounts() &&
                    each(root_, "buffers", "", &GltfCheck::checkBuffer) &&
                    each(root_, "bufferViews", "", &GltfCheck::checkBufferView) &&
                    each(root_, "accessors", "", &GltfCheck::checkAccessor) &&
                    each(root_, "images", "", &GltfCheck::checkImage) &&
                    each(root_, "textures", "", &GltfCheck::checkTexture) &&
                    each(root_, "materials", "", &GltfCheck::checkMaterial) &&
                    each(root_, "meshes", "", &GltfCheck::checkMesh) && checkNodeCount() &&
                    each(root_, "nodes", "", &GltfCheck::checkNode) && checkDrawCalls() &&
                    checkHierarchy() && each(root_, "scenes", "", &GltfCheck::checkScene) &&
                    optionalIndex(root_, "scene", "scene", "scenes");
    if (ok) return std::nullopt;
    return error_;
  }

 private:
  using ElementCheck = bool (GltfCheck::*)(const Json&, const std::string&, size_t);

  // `check` on each element of the array `key` of `parent` (if present), each an object
  bool each(const Json& parent, const char* key, const std::string& prefix, ElementCheck check) {
    const auto items = parent.find(key);
    if (items == parent.end()) return true;
    if (!items->is_array()) return fail(prefix + key, "must be an array");
    for (size_t i = 0; i < items->size(); ++i) {
      const std::string field = prefix + key + "[" + std::to_string(i) + "]";
      if (!(*items)[i].is_object()) return fail(field, "must be an object");
      if (!(this->*check)((*items)[i], field, i)) return false;
    }
    return true;
  }

  bool checkAsset() {
    const auto asset = root_.find("asset");
    if (asset == root_.end() || !asset->is_object()) return fail("asset", "is required");
    const auto version = asset->find("version");
    if (version == asset->end() || !version->is_string() ||
        !version->get_ref<const std::string&>().starts_with("2."))
      return fail("asset.version", "must be \"2.0\" (only glTF 2 models are read)");
    const auto required = root_.find("extensionsRequired");
    if (required != root_.end() && (!required->is_array() || !required->empty()))
      return fail("extensionsRequired",
                  "the model needs extensions (" + shown((*required)[0]) + "), none are supported");
    return true;
  }

  bool checkTopLevel() {
    for (const char* array : {"buffers", "bufferViews", "accessors", "images", "textures",
                              "samplers", "materials", "meshes", "nodes", "scenes", "cameras"}) {
      const auto items = root_.find(array);
      if (items != root_.end() && !items->is_array()) return fail(array, "must be an array");
    }
    // the simulator draws static models; skins and animations are only attack surface here
    for (const char* unsupported : {"skins", "animations"}) {
      const auto items = root_.find(unsupported);
      if (items != root_.end() && !(items->is_array() && items->empty()))
        return fail(unsupported, "not supported: models are drawn static");
    }
    return true;
  }

  // how many meshes and primitives there are, before any is read
  bool checkMeshCounts() {
    const size_t meshes = countOf("meshes");
    if (meshes > kMaxModelMeshes)
      return fail("meshes", std::to_string(meshes) + " meshes, more than the " +
                                std::to_string(kMaxModelMeshes) + " a model may have");
    size_t primitives = 0;
    if (meshes)
      for (const Json& mesh : root_.at("meshes"))
        if (const auto p = mesh.find("primitives"); mesh.is_object() && p != mesh.end())
          primitives += p->is_array() ? p->size() : 0;
    if (primitives > kMaxModelPrimitives)
      return fail("meshes", plural(primitives, "primitive") + ", more than the " +
                                std::to_string(kMaxModelPrimitives) + " a model may have");
    return true;
  }

  // every node draws each primitive of its mesh, once per prop and view
  bool checkDrawCalls() {
    if (draw_calls_ <= kMaxModelDrawCalls) return true;
    return fail("nodes", "the nodes make " + plural(draw_calls_, "draw call") +
                             " a frame for each prop that shows the model, more than the " +
                             std::to_string(kMaxModelDrawCalls) + " a model may make");
  }

  // a buffer's or an image's uri: base64 data of one of `media_types`, or a file in the model's
  // folder (read into files_ when `read`) holding at least `needed` bytes
  bool checkUri(const Json& uri, const std::string& field,
                std::initializer_list<std::string_view> media_types, uint64_t needed, bool read) {
    if (!uri.is_string() || uri.get_ref<const std::string&>().empty())
      return fail(field, "must be a non-empty string");
    const std::string& text = uri.get_ref<const std::string&>();
    if (text.starts_with("data:")) {
      const size_t comma = text.find(',');
      const std::string_view header = std::string_view(text).substr(5, comma - 5);
      const bool known = std::any_of(media_types.begin(), media_types.end(), [&](auto type) {
        return header.size() == type.size() + 7 && header.starts_with(type) &&
               header.ends_with(";base64");
      });
      if (comma == std::string::npos || !known)
        return fail(field,
                    "a data: URI must be base64 of type " + std::string(*media_types.begin()));
      const std::optional<uint64_t> bytes = base64Bytes(std::string_view(text).substr(comma + 1));
      if (!bytes) return fail(field, "the data: URI is not valid base64");
      if (*bytes < needed)
        return fail(field, "the data: URI holds " + plural(*bytes, "byte") + ", fewer than " +
                               std::to_string(needed));
      return true;
    }
    return checkFileUri(text, field, needed, read);
  }

  bool checkFileUri(const std::string& uri, const std::string& field, uint64_t needed, bool read) {
    const size_t scheme = uri.find(':');
    if ((scheme != std::string::npos && scheme < uri.find('/')) || uri.starts_with('/'))
      return fail(field, "must be a data: URI or a file name relative to the model");
    if (uri.find_first_of("%\\?#") != std::string::npos)
      return fail(field, "percent-encoding, '\\', '?' and '#' are not supported in file names");
    // resolved as assimp resolves it, links and all, so a link cannot lead outside the folder
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(folder_ / uri, ec);
    const fs::path inside = target.lexically_relative(folder_);
    if (ec || inside.empty() || *inside.begin() == "..")
      return fail(field, quote(uri) + " leads outside the model's folder");
    if (!read) return true;
    auto file = files_.find(target.string());
    if (file == files_.end()) {
      Result<std::string> bytes = readFileLimited(target.string(), budget_, "buffer file");
      if (!bytes) return fail(field, bytes.errors()[0].describe());
      budget_ -= bytes->size();
      file = files_.emplace(target.string(), std::move(bytes.value())).first;
    }
    if (file->second.size() < needed)
      return fail(field, quote(uri) + " has " + plural(file->second.size(), "byte") +
                             ", fewer than byteLength " + std::to_string(needed));
    return true;
  }

  bool checkBuffer(const Json& buffer, const std::string& field, size_t i) {
    uint64_t length = 0;
    if (!requiredInteger(buffer, "byteLength", field + ".byteLength", 1, kMaxModelBytes, length))
      return false;
    buffer_bytes_ += length;
    if (buffer_bytes_ > kMaxModelBytes)
      return fail(field + ".byteLength",
                  "the buffers hold more than " + std::to_string(kMaxModelBytes) + " bytes in all");
    buffer_lengths_.push_back(length);
    const auto uri = buffer.find("uri");
    if (uri != buffer.end())
      return checkUri(*uri, field + ".uri", {"application/octet-stream", "application/gltf-buffer"},
                      length, true);
    if (i != 0 || !glb_bin_length_)
      return fail(field + ".uri", "is required (only a .glb's first buffer may use its BIN chunk)");
    if (length > *glb_bin_length_)
      return fail(field + ".byteLength", std::to_string(length) + " is more than the " +
                                             plural(*glb_bin_length_, "byte") +
                                             " of the BIN chunk");
    return true;
  }

  bool checkBufferView(const Json& view, const std::string& field, size_t) {
    size_t buffer = 0;
    uint64_t length = 0;
    std::optional<uint64_t> offset, stride;
    if (!requiredIndex(view, "buffer", field + ".buffer", "buffers", buffer) ||
        !requiredInteger(view, "byteLength", field + ".byteLength", 1, kMaxModelBytes, length) ||
        !optionalInteger(view, "byteOffset", field + ".byteOffset", 0, kMaxModelBytes, offset) ||
        !optionalInteger(view, "byteStride", field + ".byteStride", 4, 252, stride))
      return false;
    if (stride && *stride % 4) return fail(field + ".byteStride", "must be a multiple of 4");
    if (offset.value_or(0) + length > buffer_lengths_[buffer])
      return fail(field + ".byteLength", "runs past the end of buffers[" + std::to_string(buffer) +
                                             "] (" + plural(buffer_lengths_[buffer], "byte") + ")");
    views_.push_back({length, stride.value_or(0)});
    return true;
  }

  bool checkAccessor(const Json& accessor, const std::string& field, size_t) {
    if (accessor.contains("sparse"))
      return fail(field + ".sparse", "sparse accessors are not supported");
    AccessorShape shape;
    size_t view = 0;  // required: without one an accessor is all zeros, of any count
    std::optional<uint64_t> offset;
    const auto type = accessor.find("type");
    if (!requiredInteger(accessor, "count", field + ".count", 1, kMaxModelVertices, shape.count) ||
        !requiredInteger(accessor, "componentType", field + ".componentType", 5120, 5126,
                         shape.component_type) ||
        !requiredIndex(accessor, "bufferView", field + ".bufferView", "bufferViews", view) ||
        !optionalInteger(accessor, "byteOffset", field + ".byteOffset", 0, kMaxModelBytes, offset))
      return false;
    const uint64_t component = componentBytes(shape.component_type);
    if (component == 0) return fail(field + ".componentType", "is not a glTF component type");
    if (type == accessor.end() || !type->is_string() ||
        !componentsOfType(type->get_ref<const std::string&>()))
      return fail(field + ".type", "must be SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
    shape.type = type->get<std::string>();
    accessor_elements_ += shape.count;
    if (accessor_elements_ > kMaxModelVertices)
      return fail(field + ".count", "the accessors hold more than " +
                                        std::to_string(kMaxModelVertices) + " elements in all");
    const uint64_t element = component * componentsOfType(shape.type);
    const uint64_t stride = views_[view].stride ? views_[view].stride : element;
    if (stride < element)
      return fail(field + ".type", "its elements are wider than the byteStride of bufferViews[" +
                                       std::to_string(view) + "]");
    if (offset.value_or(0) % component)
      return fail(field + ".byteOffset", "must be a multiple of the component size");
    if (offset.value_or(0) + stride * (shape.count - 1) + element > views_[view].length)
      return fail(field + ".count", plural(shape.count, "element") +
                                        " run past the end of bufferViews[" + std::to_string(view) +
                                        "]");
    accessors_.push_back(shape);
    return true;
  }

  bool checkImage(const Json& image, const std::string& field, size_t) {
    const auto uri = image.find("uri");
    if (uri != image.end())
      return checkUri(*uri, field + ".uri", {"image/png", "image/jpeg"}, 0, false);
    return optionalIndex(image, "bufferView", field + ".bufferView", "bufferViews");
  }

  bool checkTexture(const Json& texture, const std::string& field, size_t) {
    return optionalIndex(texture, "source", field + ".source", "images") &&
           optionalIndex(texture, "sampler", field + ".sampler", "samplers");
  }

  // every texture a material names, at its place in the material
  bool checkMaterial(const Json& material, const std::string& field, size_t) {
    auto texture = [&](const Json& parent, const char* key, const std::string& prefix) {
      const auto info = parent.find(key);
      if (info == parent.end()) return true;
      if (!info->is_object()) return fail(prefix + key, "must be an object");
      return optionalIndex(*info, "index", prefix + key + ".index", "textures");
    };
    const auto pbr = material.find("pbrMetallicRoughness");
    if (pbr != material.end()) {
      if (!pbr->is_object()) return fail(field + ".pbrMetallicRoughness", "must be an object");
      const std::string prefix = field + ".pbrMetallicRoughness.";
      if (!texture(*pbr, "baseColorTexture", prefix) ||
          !texture(*pbr, "metallicRoughnessTexture", prefix))
        return false;
    }
    return texture(material, "normalTexture", field + ".") &&
           texture(material, "occlusionTexture", field + ".") &&
           texture(material, "emissiveTexture", field + ".");
  }

  bool checkMesh(const Json& mesh, const std::string& field, size_t) {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array() || primitives->empty())
      return fail(field + ".primitives", "must be a non-empty array");
    mesh_vertices_.push_back(0);
    return each(mesh, "primitives", field + ".", &GltfCheck::checkPrimitive);
  }

  // an accessor a primitive's attribute names: `count` elements, VEC3 floats where `vec3`
  bool checkAttribute(const Json& value, const std::string& field, uint64_t count, bool vec3) {
    if (!isIndex(value, field, "accessors")) return false;
    const AccessorShape& shape = accessors_[value.get<size_t>()];
    if (vec3 && (shape.type != "VEC3" || shape.component_type != kFloat))
      return fail(field, "must name a VEC3 accessor of floats");
    if (shape.count != count)
      return fail(field, "has " + plural(shape.count, "element") + ", POSITION has " +
                             std::to_string(count));
    return true;
  }

  bool checkPrimitive(const Json& primitive, const std::string& field, size_t) {
    std::optional<uint64_t> mode;
    if (!optionalInteger(primitive, "mode", field + ".mode", 0, 6, mode)) return false;
    if (mode.value_or(4) != 4)
      return fail(field + ".mode", "only triangles can be drawn (got " + std::to_string(*mode) +
                                       ", " + primitiveModeName(*mode) + ")");
    if (primitive.contains("targets"))
      return fail(field + ".targets", "morph targets are not supported");
    const auto attributes = primitive.find("attributes");
    if (attributes == primitive.end() || !attributes->is_object())
      return fail(field + ".attributes", "is required");
    const auto position = attributes->find("POSITION");
    if (position == attributes->end()) return fail(field + ".attributes.POSITION", "is required");
    if (!isIndex(*position, field + ".attributes.POSITION", "accessors")) return false;
    const uint64_t vertices = accessors_[position->get<size_t>()].count;
    for (const auto& [name, accessor] : attributes->items())
      if (!checkAttribute(accessor, field + ".attributes." + name, vertices,
                          name == "POSITION" || name == "NORMAL"))
        return false;
    std::optional<size_t> indices;
    if (!optionalIndex(primitive, "indices", field + ".indices", "accessors", &indices) ||
        !optionalIndex(primitive, "material", field + ".material", "materials"))
      return false;
    uint64_t drawn = vertices;
    if (indices) {
      const AccessorShape& shape = accessors_[*indices];
      if (shape.type != "SCALAR" || (shape.component_type != 5121 && shape.component_type != 5123 &&
                                     shape.component_type != 5125))
        return fail(field + ".indices", "must name a SCALAR accessor of unsigned integers");
      drawn = std::max(drawn, shape.count);
    }
    mesh_vertices_.back() += drawn;
    return true;
  }

  bool checkNodeCount() {
    const size_t nodes = countOf("nodes");
    if (nodes > kMaxModelNodes)
      return fail("nodes", plural(nodes, "node") + ", more than the " +
                               std::to_string(kMaxModelNodes) + " allowed");
    parents_.assign(nodes, std::nullopt);
    return true;
  }

  bool checkNode(const Json& node, const std::string& field, size_t i) {
    std::optional<size_t> mesh;
    if (node.contains("skin"))
      return fail(field + ".skin", "not supported: models are drawn static");
    if (!optionalIndex(node, "mesh", field + ".mesh", "meshes", &mesh) ||
        !optionalIndex(node, "camera", field + ".camera", "cameras"))
      return false;
    if (mesh) {
      node_vertices_ += mesh_vertices_[*mesh];
      draw_calls_ += root_.at("meshes")[*mesh].at("primitives").size();
    }
    static const std::pair<const char*, size_t> kTransforms[] = {
        {"matrix", 16}, {"translation", 3}, {"rotation", 4}, {"scale", 3}};
    for (const auto& [key, size] : kTransforms) {
      const auto value = node.find(key);
      if (value != node.end() &&
          (!value->is_array() || value->size() != size ||
           !std::all_of(value->begin(), value->end(), [](const Json& v) { return v.is_number(); })))
        return fail(field + "." + key, "must be " + std::to_string(size) + " numbers");
    }
    const auto children = node.find("children");
    if (children == node.end()) return true;
    if (!children->is_array()) return fail(field + ".children", "must be an array");
    for (size_t c = 0; c < children->size(); ++c) {
      const std::string child_field = field + ".children[" + std::to_string(c) + "]";
      if (!isIndex((*children)[c], child_field, "nodes")) return false;
      const size_t child = (*children)[c].get<size_t>();
      if (child == i) return fail(child_field, "a node cannot be its own child");
      if (parents_[child])
        return fail("nodes[" + std::to_string(child) + "]",
                    "has two parents, nodes[" + std::to_string(*parents_[child]) + "] and nodes[" +
                        std::to_string(i) + "]");
      parents_[child] = i;
    }
    return true;
  }

  // depth first from every root, with a stack rather than recursion: a node out of reach of
  // every root is on a cycle (each node has one parent at most)
  bool checkHierarchy() {
    std::vector<bool> reached(parents_.size(), false);
    std::vector<std::pair<size_t, size_t>> pending;  // node, its depth
    for (size_t i = 0; i < parents_.size(); ++i)
      if (!parents_[i]) pending.emplace_back(i, 1);
    while (!pending.empty()) {
      const auto [node, depth] = pending.back();
      pending.pop_back();
      reached[node] = true;
      if (depth > kMaxModelNodeDepth)
        return fail("nodes[" + std::to_string(node) + "]",
                    "lies " + std::to_string(depth) + " levels deep, more than the " +
                        std::to_string(kMaxModelNodeDepth) + " allowed");
      const Json& element = root_.at("nodes")[node];
      if (const auto children = element.find("children"); children != element.end())
        for (const Json& child : *children) pending.emplace_back(child.get<size_t>(), depth + 1);
    }
    const auto unreached = std::find(reached.begin(), reached.end(), false);
    if (unreached != reached.end())
      return fail("nodes[" + std::to_string(unreached - reached.begin()) + "]",
                  "is on a cycle of children, or below one");
    if (node_vertices_ > kMaxModelVertices)
      return fail("nodes", "the nodes draw " + plural(node_vertices_, "vertex") +
                               ", more than the " + std::to_string(kMaxModelVertices) + " allowed");
    return true;
  }

  bool checkScene(const Json& scene, const std::string& field, size_t) {
    const auto roots = scene.find("nodes");
    if (roots == scene.end()) return true;
    if (!roots->is_array()) return fail(field + ".nodes", "must be an array");
    for (size_t r = 0; r < roots->size(); ++r) {
      const std::string root_field = field + ".nodes[" + std::to_string(r) + "]";
      if (!isIndex((*roots)[r], root_field, "nodes")) return false;
      if (parents_[(*roots)[r].get<size_t>()]) return fail(root_field, "is not a root node");
    }
    return true;
  }

  fs::path folder_;
  std::optional<size_t> glb_bin_length_;
  size_t budget_;
  CheckedFiles& files_;
  uint64_t buffer_bytes_ = 0, accessor_elements_ = 0, node_vertices_ = 0, draw_calls_ = 0;
  std::vector<uint64_t> buffer_lengths_;
  std::vector<BufferViewShape> views_;
  std::vector<AccessorShape> accessors_;
  std::vector<uint64_t> mesh_vertices_;  // drawn by one instance of each mesh
  std::vector<std::optional<size_t>> parents_;
};

}  // namespace

std::optional<Error> checkGltf(const std::string& path, const fs::path& folder, const Json& root,
                               std::optional<size_t> glb_bin_length, size_t budget,
                               CheckedFiles& files) {
  return GltfCheck(path, folder, root, glb_bin_length, budget, files).run();
}

}  // namespace rcvsim::gltf
