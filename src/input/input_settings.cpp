#include "rcvsim/input/input_settings.h"

#include <array>

namespace rcvsim {

namespace {
constexpr std::array<std::string_view, kActionCount> kActionNames = {
    "throttle_forward", "throttle_back", "steer_left",  "steer_right",   "gear_toggle",
    "handbrake_toggle", "next_camera",   "prev_camera", "tow",           "carry",
    "toggle_stats",     "mute",          "pause",       "reset_vehicle", "quit",
};
constexpr std::array<std::string_view, kActionCount> kActionLabels = {
    "Throttle forward",
    "Throttle back",
    "Steer left",
    "Steer right",
    "Low gear on/off",
    "Handbrake on/off",
    "Next camera",
    "Previous camera",
    "Tow rope",
    "Carry object",
    "Frame times on/off",
    "Mute sound",
    "Pause / menu",
    "Reset the vehicle to its last safe pose",
    "Quit",
};
constexpr std::array<std::string_view, kAnalogTargetCount> kAnalogTargetNames = {
    "throttle", "steering", "throttle_forward", "throttle_back", "steer_left", "steer_right",
};
// a name missing from a list would shift every later one
static_assert(kActionNames.back() == "quit");
static_assert(kActionLabels.back() == "Quit");
static_assert(kAnalogTargetNames.back() == "steer_right");
}  // namespace

std::string_view actionName(Action action) {
  return kActionNames[static_cast<std::size_t>(action)];
}

std::string_view analogTargetName(AnalogTarget target) {
  return kAnalogTargetNames[static_cast<std::size_t>(target)];
}

std::string_view actionLabel(Action action) {
  return kActionLabels[static_cast<std::size_t>(action)];
}

}  // namespace rcvsim
