// The JSON text of a glTF model: parsed within limits on nesting, size and duplicate keys, with
// each problem located at its line and column in the text.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "rcvsim/core/result.h"

namespace rcvsim::gltf {

/// The JSON of `text` as an object, or the first problem in it, at its line and column.
Result<nlohmann::json> parseJson(std::string_view text, const std::string& path);

/// Sets the line and column of `error` to where its field (a path such as
/// "meshes[0].primitives[1].mode") starts in `text`: its key, or its value in an array; a field
/// that is not there (a required key) at the deepest element of its path that is.
void locateField(std::string_view text, Error& error);

/// A JSON value for a message: scalars as written (shortened), containers by kind.
std::string shown(const nlohmann::json& value);
/// "1 vertex", "3 vertexs": a count and what it counts.
std::string plural(size_t n, const std::string& what);

/// The chunks of a .glb: its JSON, and the length of its BIN chunk if it has one.
struct GlbChunks {
  std::string_view json;             ///< the JSON chunk's text
  std::optional<size_t> bin_length;  ///< the BIN chunk's length, if there is one
};
/// The chunks of the .glb `bytes`, or why they are not a valid one.
Result<GlbChunks> splitGlb(std::string_view bytes, const std::string& path);

/// The FLOAT componentType.
inline constexpr uint64_t kFloat = 5126;
/// Bytes per component of a glTF componentType, 0 for none.
uint64_t componentBytes(uint64_t component_type);
/// Components of an accessor type ("VEC3": 3), 0 for none.
uint64_t componentsOfType(const std::string& type);
/// The name of a primitive's mode ("triangle strip").
const char* primitiveModeName(uint64_t mode);
/// The decoded size of base64 text, or nothing when it is not base64.
std::optional<uint64_t> base64Bytes(std::string_view text);

}  // namespace rcvsim::gltf
