#include "rcvsim/input/control_input.h"

#include <SDL_joystick.h>
#include <SDL_log.h>

#include <algorithm>

namespace rcvsim {

namespace {
// SDL axes are -32768..32767 (triggers 0..32767); both ends must read exactly full.
float normalizedAxis(Sint16 value) {
  return std::clamp(static_cast<float>(value) / SDL_JOYSTICK_AXIS_MAX, -1.0f, 1.0f);
}
}  // namespace

ControlInput::ControlInput(const InputConfig& config)
    : bindings_(config.bindings), mapper_(config.settings) {
  for (std::size_t i = 0; i < kActionCount; ++i) {
    for (SDL_Keycode key : bindings_.keys[i]) key_actions_[key] = static_cast<Action>(i);
    for (SDL_GameControllerButton button : bindings_.buttons[i]) {
      button_actions_[static_cast<std::size_t>(button)] = static_cast<Action>(i);
    }
  }
  // controllers plugged in before we existed; their added events may already have been pumped
  for (int device = 0; device < SDL_NumJoysticks(); ++device) {
    if (SDL_IsGameController(device)) openPad(device);
  }
}

ControlInput::~ControlInput() = default;

bool ControlInput::handleEvent(const SDL_Event& event) {
  switch (event.type) {
    case SDL_KEYDOWN: {
      const SDL_Keycode key = event.key.keysym.sym;
      const auto it = key_actions_.find(key);
      if (it == key_actions_.end()) return false;
      if (held_keys_.insert(key).second) mapper_.press(it->second);  // auto-repeat is not a press
      return true;
    }
    case SDL_KEYUP: {
      const SDL_Keycode key = event.key.keysym.sym;
      const auto it = key_actions_.find(key);
      if (it == key_actions_.end()) return false;
      if (held_keys_.erase(key) > 0) mapper_.release(it->second);
      return true;
    }
    case SDL_CONTROLLERDEVICEADDED:
      openPad(event.cdevice.which);  // a device index
      return true;
    case SDL_CONTROLLERDEVICEREMOVED:
      closePad(event.cdevice.which);  // an instance id
      return true;
    default:
      return false;
  }
}

ControlFrame ControlInput::frame(double dt) {
  for (Pad& pad : pads_) {
    SDL_GameController* controller = pad.controller.get();
    // buttons are polled rather than taken from events so that a frame sees one consistent state
    for (std::size_t b = 0; b < button_actions_.size(); ++b) {
      if (!button_actions_[b]) continue;
      const bool down =
          SDL_GameControllerGetButton(controller, static_cast<SDL_GameControllerButton>(b)) != 0;
      if (down == pad.down[b]) continue;
      pad.down[b] = down;
      if (down) {
        mapper_.press(*button_actions_[b]);
      } else {
        mapper_.release(*button_actions_[b]);
      }
    }
    for (std::size_t t = 0; t < kAnalogTargetCount; ++t) {
      for (const AxisBinding& binding : bindings_.axes[t]) {
        const float raw = normalizedAxis(SDL_GameControllerGetAxis(controller, binding.axis));
        mapper_.gamepadAxis(static_cast<AnalogTarget>(t), binding.inverted ? -raw : raw);
      }
    }
  }
  return mapper_.frame(dt);
}

void ControlInput::openPad(int device_index) {
  const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(device_index);
  const bool known =
      std::any_of(pads_.begin(), pads_.end(), [id](const Pad& pad) { return pad.id == id; });
  if (id < 0 || known) return;
  SDL_GameController* controller = SDL_GameControllerOpen(device_index);
  if (controller == nullptr) {
    SDL_LogWarn(SDL_LOG_CATEGORY_INPUT, "cannot open game controller %d: %s", device_index,
                SDL_GetError());
    return;
  }
  pads_.push_back(Pad{std::unique_ptr<SDL_GameController, CloseController>(controller), id, {}});
}

void ControlInput::closePad(SDL_JoystickID id) {
  const auto it =
      std::find_if(pads_.begin(), pads_.end(), [id](const Pad& pad) { return pad.id == id; });
  if (it == pads_.end()) return;
  // a button held while the cable came out must not stay held
  for (std::size_t b = 0; b < it->down.size(); ++b) {
    if (it->down[b] && button_actions_[b]) mapper_.release(*button_actions_[b]);
  }
  pads_.erase(it);
}

}  // namespace rcvsim
