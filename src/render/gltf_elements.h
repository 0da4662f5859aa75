// Checks of a glTF file's elements (internal): the first problem found, with the element it is
// in, and the members that index the top-level arrays or hold bounded integers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "gltf_json.h"

namespace rcvsim::gltf {

/// What every check of a glTF file's JSON starts from; the first problem is kept.
class ElementChecks {
 protected:
  using Json = nlohmann::json;
  ElementChecks(const std::string& path, const Json& root) : path_(path), root_(root) {}

  /// Keeps the first problem: `message` about `field` (e.g. "meshes[0].primitives[1].mode").
  bool fail(const std::string& field, const std::string& message) {
    if (!error_) error_ = Error{path_, 0, 0, field, message};
    return false;
  }

  /// The length of the top-level array `array`, 0 when it is missing or not an array.
  size_t countOf(const char* array) const {
    const auto items = root_.find(array);
    return items != root_.end() && items->is_array() ? items->size() : 0;
  }

  // `value` as an index into the top-level array `array`
  bool isIndex(const Json& value, const std::string& field, const char* array) {
    const size_t count = countOf(array);
    if (value.is_number_unsigned() && value.get<uint64_t>() < count) return true;
    return fail(field, "must be an index into `" + std::string(array) + "` (" +
                           (count ? "0 to " + std::to_string(count - 1) : "which is empty") +
                           "), got " + shown(value));
  }

  // the member `key` of `object`, when present, as an index into `array`
  bool optionalIndex(const Json& object, const char* key, const std::string& field,
                     const char* array, std::optional<size_t>* out = nullptr) {
    const auto value = object.find(key);
    if (value == object.end()) return true;
    if (!isIndex(*value, field, array)) return false;
    if (out) *out = value->get<size_t>();
    return true;
  }

  bool requiredIndex(const Json& object, const char* key, const std::string& field,
                     const char* array, size_t& out) {
    std::optional<size_t> index;
    if (!optionalIndex(object, key, field, array, &index)) return false;
    if (!index) return fail(field, "is required");
    out = *index;
    return true;
  }

  // the member `key` of `object`, when present, as an integer in [min, max]
  bool optionalInteger(const Json& object, const char* key, const std::string& field, uint64_t min,
                       uint64_t max, std::optional<uint64_t>& out) {
    const auto value = object.find(key);
    if (value == object.end()) return true;
    if (value->is_number_unsigned() && value->get<uint64_t>() >= min &&
        value->get<uint64_t>() <= max) {
      out = value->get<uint64_t>();
      return true;
    }
    return fail(field, "must be an integer from " + std::to_string(min) + " to " +
                           std::to_string(max) + ", got " + shown(*value));
  }

  bool requiredInteger(const Json& object, const char* key, const std::string& field, uint64_t min,
                       uint64_t max, uint64_t& out) {
    std::optional<uint64_t> value;
    if (!optionalInteger(object, key, field, min, max, value)) return false;
    if (!value) return fail(field, "is required");
    out = *value;
    return true;
  }

  std::string path_;
  const Json& root_;
  std::optional<Error> error_;
};

}  // namespace rcvsim::gltf
