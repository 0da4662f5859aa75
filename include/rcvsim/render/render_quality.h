// The views' detail a trainee may lower on a laptop that cannot keep up (the launcher's
// settings, --quality); the renderer's settings take it (applyQuality in renderer.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rcvsim {

/// How much detail the views draw, for a laptop that cannot keep up.
enum class RenderQuality : uint8_t {
  Low,     ///< coarse terrain (4 px of error), thin dust, the small windows' reach 40 m
  Medium,  ///< 2 px, two thirds of the dust, 60 m
  High,    ///< the defaults: 1 px, all the dust, 80 m
};
/// "low", "medium" or "high"; none for anything else.
std::optional<RenderQuality> renderQualityOf(const std::string& name);
/// The quality's name.
const char* renderQualityName(RenderQuality quality);

}  // namespace rcvsim
