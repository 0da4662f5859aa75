#include "gltf_writer.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace rcvsim::assetgen {

int Model::addMaterial(const Material& m) {
  materials.push_back(m);
  return static_cast<int>(materials.size()) - 1;
}

int Model::addMesh(Mesh m) {
  meshes.push_back(std::move(m));
  return static_cast<int>(meshes.size()) - 1;
}

int Model::addNode(const std::string& name, int mesh, V3 translation, int parent,
                   std::array<double, 4> rotation) {
  Node n;
  n.name = name;
  n.mesh = mesh;
  n.translation = translation;
  n.rotation = rotation;
  nodes.push_back(std::move(n));
  const int id = static_cast<int>(nodes.size()) - 1;
  if (parent < 0) {
    roots.push_back(id);
  } else {
    nodes[parent].children.push_back(id);
  }
  return id;
}

int Model::findNode(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::size_t Model::vertexCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes)
    for (const Prim& p : m.prims) n += p.vertexCount();
  return n;
}

std::size_t Model::triangleCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes)
    for (const Prim& p : m.prims) n += p.triangleCount();
  return n;
}

std::size_t Model::drawnVertexCount() const {
  std::size_t n = 0;
  for (const Node& node : nodes) {
    if (node.mesh < 0) continue;
    for (const Prim& p : meshes[node.mesh].prims) n += p.vertexCount();
  }
  return n;
}

std::size_t Model::drawnTriangleCount() const {
  std::size_t n = 0;
  for (const Node& node : nodes) {
    if (node.mesh < 0) continue;
    for (const Prim& p : meshes[node.mesh].prims) n += p.triangleCount();
  }
  return n;
}

std::string base64(const std::vector<unsigned char>& data) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8) | data[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = data.size() - i;
  if (rest == 1) {
    const uint32_t v = uint32_t{data[i]} << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (rest == 2) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

namespace {

// simulator frame (x forward, y left, z up) -> glTF (Y up): (x, z, -y)
V3 toYUp(V3 v) {
  return {v.x, v.z, -v.y};
}

float toFloat(double v) {
  const auto f = static_cast<float>(v);
  return f == 0.0f ? 0.0f : f;  // no negative zero in the files
}

// shortest text that reads back as the same float
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, toFloat(v));
  if (r.ec != std::errc()) throw std::runtime_error("number format");
  return std::string(buf, r.ptr);
}

std::string num(int v) {
  return std::to_string(v);
}
std::string num(std::size_t v) {
  return std::to_string(v);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) throw std::runtime_error("control char in name");
    out += c;
  }
  return out + "\"";
}

class Buffer {
 public:
  std::size_t size() const { return bytes_.size(); }
  void align4() {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  }
  void putFloat(float f) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);  // glTF is little-endian, as is every target we build for
    bytes_.insert(bytes_.end(), b, b + 4);
  }
  void putU16(uint16_t v) {
    bytes_.push_back(static_cast<unsigned char>(v & 0xff));
    bytes_.push_back(static_cast<unsigned char>(v >> 8));
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

struct Writer {
  Buffer buffer;
  std::vector<std::string> views;
  std::vector<std::string> accessors;

  int view(std::size_t offset, std::size_t length, int target) {
    views.push_back("{\"buffer\":0,\"byteOffset\":" + num(offset) +
                    ",\"byteLength\":" + num(length) + ",\"target\":" + num(target) + "}");
    return static_cast<int>(views.size()) - 1;
  }

  int vec3(const std::vector<V3>& data, bool with_bounds, bool y_up) {
    buffer.align4();
    const std::size_t start = buffer.size();
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {-lo[0], -lo[1], -lo[2]};
    for (const V3& raw : data) {
      const V3 v = y_up ? toYUp(raw) : raw;
      const float f[3] = {toFloat(v.x), toFloat(v.y), toFloat(v.z)};
      for (int k = 0; k < 3; ++k) {
        buffer.putFloat(f[k]);
        lo[k] = std::min(lo[k], f[k]);
        hi[k] = std::max(hi[k], f[k]);
      }
    }
    const int v = view(start, buffer.size() - start, 34962);
    std::string a = "{\"bufferView\":" + num(v) +
                    ",\"componentType\":5126,\"count\":" + num(data.size()) + ",\"type\":\"VEC3\"";
    if (with_bounds) {
      a += ",\"min\":[" + num(lo[0]) + "," + num(lo[1]) + "," + num(lo[2]) + "]";
      a += ",\"max\":[" + num(hi[0]) + "," + num(hi[1]) + "," + num(hi[2]) + "]";
    }
    accessors.push_back(a + "}");
    return static_cast<int>(accessors.size()) - 1;
  }

  int vec2(const std::vector<UV>& data) {
    buffer.align4();
    const std::size_t start = buffer.size();
    for (const UV& uv : data) {
      buffer.putFloat(toFloat(uv[0]));
      buffer.putFloat(toFloat(uv[1]));
    }
    const int v = view(start, buffer.size() - start, 34962);
    accessors.push_back("{\"bufferView\":" + num(v) + ",\"componentType\":5126,\"count\":" +
                        num(data.size()) + ",\"type\":\"VEC2\"}");
    return static_cast<int>(accessors.size()) - 1;
  }

  int indices(const std::vector<uint32_t>& idx, std::size_t vertex_count) {
    if (vertex_count > 65535) throw std::runtime_error("primitive too large for 16-bit indices");
    buffer.align4();
    const std::size_t start = buffer.size();
    for (uint32_t i : idx) buffer.putU16(static_cast<uint16_t>(i));
    const int v = view(start, buffer.size() - start, 34963);
    accessors.push_back("{\"bufferView\":" + num(v) + ",\"componentType\":5123,\"count\":" +
                        num(idx.size()) + ",\"type\":\"SCALAR\"}");
    return static_cast<int>(accessors.size()) - 1;
  }
};

template <typename T>
std::string joinLines(const std::vector<T>& items) {
  std::string out = "[\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += "    " + items[i];
    out += (i + 1 < items.size()) ? ",\n" : "\n";
  }
  return out + "  ]";
}

std::string materialJson(const Material& m) {
  std::string s =
      "{\"name\":" + quote(m.name) + ",\"pbrMetallicRoughness\":{\"baseColorFactor\":[" +
      num(m.color[0]) + "," + num(m.color[1]) + "," + num(m.color[2]) + "," + num(m.color[3]) +
      "],\"metallicFactor\":" + num(m.metallic) + ",\"roughnessFactor\":" + num(m.roughness) + "}";
  if (m.blend) s += ",\"alphaMode\":\"BLEND\"";
  if (m.double_sided) s += ",\"doubleSided\":true";
  return s + "}";
}

std::string nodeJson(const Node& n) {
  std::string s = "{\"name\":" + quote(n.name);
  if (n.mesh >= 0) s += ",\"mesh\":" + num(n.mesh);
  const V3 t = toYUp(n.translation);
  if (t.x != 0.0 || t.y != 0.0 || t.z != 0.0)
    s += ",\"translation\":[" + num(t.x) + "," + num(t.y) + "," + num(t.z) + "]";
  const auto& q = n.rotation;
  if (q[0] != 0.0 || q[1] != 0.0 || q[2] != 0.0 || q[3] != 1.0) {
    const V3 v = toYUp({q[0], q[1], q[2]});  // a proper rotation maps the axis like a vector
    s += ",\"rotation\":[" + num(v.x) + "," + num(v.y) + "," + num(v.z) + "," + num(q[3]) + "]";
  }
  if (!n.children.empty()) {
    s += ",\"children\":[";
    for (std::size_t i = 0; i < n.children.size(); ++i) {
      if (i) s += ',';
      s += num(n.children[i]);
    }
    s += "]";
  }
  if (!n.extras.empty()) s += ",\"extras\":" + n.extras;
  return s + "}";
}

}  // namespace

std::string toGltf(const Model& model) {
  Writer w;
  std::vector<std::string> meshes;
  for (const Mesh& mesh : model.meshes) {
    std::string prims;
    for (std::size_t i = 0; i < mesh.prims.size(); ++i) {
      const Prim& p = mesh.prims[i];
      if (p.pos.empty()) throw std::runtime_error("empty primitive in " + mesh.name);
      const int pos = w.vec3(p.pos, true, true);
      const int nrm = w.vec3(p.nrm, false, true);
      const int uv = w.vec2(p.uv);
      const int idx = w.indices(p.idx, p.pos.size());
      if (i) prims += ',';
      prims += "{\"attributes\":{\"POSITION\":" + num(pos) + ",\"NORMAL\":" + num(nrm) +
               ",\"TEXCOORD_0\":" + num(uv) + "},\"indices\":" + num(idx) +
               ",\"material\":" + num(p.material) + ",\"mode\":4}";
    }
    meshes.push_back("{\"name\":" + quote(mesh.name) + ",\"primitives\":[" + prims + "]}");
  }
  w.buffer.align4();

  std::vector<std::string> materials, nodes;
  for (const Material& m : model.materials) materials.push_back(materialJson(m));
  for (const Node& n : model.nodes) nodes.push_back(nodeJson(n));
  std::string roots;
  for (std::size_t i = 0; i < model.roots.size(); ++i) {
    if (i) roots += ',';
    roots += num(model.roots[i]);
  }

  std::string out = "{\n";
  out += "  \"asset\":{\"version\":\"2.0\",\"generator\":\"rcvsim-assetgen\"},\n";
  out += "  \"scene\":0,\n";
  out += "  \"scenes\":[{\"name\":" + quote(model.name) + ",\"nodes\":[" + roots + "]}],\n";
  out += "  \"nodes\":" + joinLines(nodes) + ",\n";
  out += "  \"meshes\":" + joinLines(meshes) + ",\n";
  out += "  \"materials\":" + joinLines(materials) + ",\n";
  out += "  \"accessors\":" + joinLines(w.accessors) + ",\n";
  out += "  \"bufferViews\":" + joinLines(w.views) + ",\n";
  out += "  \"buffers\":[{\"byteLength\":" + num(w.buffer.size()) +
         ",\"uri\":\"data:application/octet-stream;base64," + base64(w.buffer.bytes()) + "\"}]\n";
  out += "}\n";
  return out;
}

}  // namespace rcvsim::assetgen
