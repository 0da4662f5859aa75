// What a briefing screen lists: every action and the controls bound to it, named as the
// operator sees them (keys as the current keyboard layout labels them, gamepad controls by name).
#pragma once

#include <SDL_scancode.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rcvsim/input/bindings.h"

namespace rcvsim {

/// Which device a legend describes.
enum class ControlDevice : uint8_t { Keyboard, Gamepad };

/// The name the user's keyboard layout gives the key at `code` (e.g. "Z" for SDL_SCANCODE_W on
/// AZERTY), or SDL's US-layout name for that position while no layout is known (SDL video not
/// initialised).
std::string keyLabel(SDL_Scancode code);

/// Each action with something bound on `device`, in Action order, as its label ("Tow rope") and
/// its controls joined by " / " ("W / Up", "Left stick up / Right trigger").
std::vector<std::pair<std::string, std::string>> controlsLegend(const InputConfig& config,
                                                                ControlDevice device);

}  // namespace rcvsim
