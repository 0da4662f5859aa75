// The checks of a glTF file's JSON against what assimp and the loader can take safely
// (internal): every reference in range, triangles only, buffers inside the model's folder and
// within the byte budget, and the limits of model.h.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "gltf_json.h"

namespace rcvsim::gltf {

/// The bytes of each file assimp may read, by canonical path: the model and its buffer files.
using CheckedFiles = std::map<std::string, std::string>;

/// The first problem of the glTF JSON `root` of the model at `path` (in `folder`), with the
/// element it is in; its external buffers are read into `files`, `budget` bytes at most. A .glb's
/// own BIN chunk is `glb_bin_length` long.
std::optional<Error> checkGltf(const std::string& path, const std::filesystem::path& folder,
                               const nlohmann::json& root, std::optional<size_t> glb_bin_length,
                               size_t budget, CheckedFiles& files);

}  // namespace rcvsim::gltf
