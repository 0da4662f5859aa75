#include "rcvsim/input/control_input.h"

#include <SDL_joystick.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "rcvsim/core/log.h"

namespace rcvsim {

namespace {

// SDL axes are -32768..32767 (triggers 0..32767); both ends must read exactly full.
float normalizedAxis(Sint16 value) {
  return std::clamp(static_cast<float>(value) / SDL_JOYSTICK_AXIS_MAX, -1.0f, 1.0f);
}

// whether the file holds anything but blank lines and # comments
bool hasContent(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') return true;
  }
  return false;
}

}  // namespace

int loadGamepadMappings(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return 0;
  SDL_ClearError();
  const int added = SDL_GameControllerAddMappingsFromFile(path.c_str());
  if (added < 0) {
    logWarning("cannot read game controller mappings from " + path + ": " + SDL_GetError());
    return -1;
  }
  // SDL skips what it cannot use without a word, so a wrong file would otherwise go unnoticed
  if (added == 0 && hasContent(path)) {
    logWarning(path + " holds no game controller mapping for " + SDL_GetPlatform() +
               "; expected lines as in gamecontrollerdb.txt "
               "(https://github.com/mdqinc/SDL_GameControllerDB)");
    return -1;
  }
  return added;
}

ControlInput::ControlInput(const InputConfig& config)
    : bindings_(config.bindings), mapper_(config.settings), rumble_(config.settings.rumble) {
  for (std::size_t i = 0; i < kActionCount; ++i) {
    for (SDL_Scancode key : bindings_.keys[i]) key_actions_[key] = static_cast<Action>(i);
    for (SDL_GameControllerButton button : bindings_.buttons[i]) {
      button_actions_[static_cast<std::size_t>(button)] = static_cast<Action>(i);
    }
  }
  // devices plugged in before we existed; their added events may already have been pumped
  for (int device = 0; device < SDL_NumJoysticks(); ++device) {
    if (SDL_IsGameController(device)) {
      openPad(device);
    } else {
      warnNotGameController(device);
    }
  }
}

ControlInput::~ControlInput() = default;

bool ControlInput::handleEvent(const SDL_Event& event) {
  switch (event.type) {
    case SDL_KEYDOWN: {
      const SDL_Scancode key = event.key.keysym.scancode;
      const auto it = key_actions_.find(key);
      if (it == key_actions_.end()) return false;
      if (held_keys_.insert(key).second) mapper_.press(it->second);  // auto-repeat is not a press
      return true;
    }
    case SDL_KEYUP: {
      const SDL_Scancode key = event.key.keysym.scancode;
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
    case SDL_JOYDEVICEADDED:  // a game controller also comes as SDL_CONTROLLERDEVICEADDED
      if (!SDL_IsGameController(event.jdevice.which)) warnNotGameController(event.jdevice.which);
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

void ControlInput::rumble(double strength, int milliseconds) {
  // SDL reads a duration of 0 as "until told otherwise"
  if (!rumble_ || milliseconds <= 0) return;
  const auto level = static_cast<Uint16>(std::lround(std::clamp(strength, 0.0, 1.0) * 0xFFFF));
  for (Pad& pad : pads_) {
    SDL_GameController* controller = pad.controller.get();
    // both motors alike: pads differ in which of the two they have
    if (SDL_GameControllerHasRumble(controller)) {
      SDL_GameControllerRumble(controller, level, level, static_cast<Uint32>(milliseconds));
    }
  }
}

void ControlInput::openPad(int device_index) {
  const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(device_index);
  const bool known =
      std::any_of(pads_.begin(), pads_.end(), [id](const Pad& pad) { return pad.id == id; });
  if (id < 0 || known) return;
  SDL_GameController* controller = SDL_GameControllerOpen(device_index);
  if (controller == nullptr) {
    logWarning("cannot open game controller " + std::to_string(device_index) + ": " +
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

void ControlInput::warnNotGameController(int device_index) {
  // instance ids are never reused, so this only grows by one per unusable device plugged in
  const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(device_index);
  if (id < 0 || !unusable_joysticks_.insert(id).second) return;
  const char* name = SDL_JoystickNameForIndex(device_index);
  char guid[33];
  SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(device_index), guid, sizeof guid);
  logWarning("joystick \"" + std::string(name != nullptr ? name : "unnamed") + "\" (GUID " + guid +
             ") is not a known game controller, so it is not used; to use it, add an SDL mapping "
             "for that GUID to the SDL_GAMECONTROLLERCONFIG environment variable or to a "
             "gamecontrollerdb.txt file (https://github.com/mdqinc/SDL_GameControllerDB)");
}

}  // namespace rcvsim
