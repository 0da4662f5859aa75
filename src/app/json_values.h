// Internal to src/app: how the app's JSON files write values.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace rcvsim {

/// Keys in the order written: a person reads the files too.
using Json = nlohmann::ordered_json;

/// JSON has no NaN or infinity: a figure that is not a number is written as unknown (null).
inline Json finiteJson(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

}  // namespace rcvsim
