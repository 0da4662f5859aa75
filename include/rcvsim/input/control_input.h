// The SDL half of the input: keyboard events and game controllers in, ControlFrame out.
#pragma once

#include <SDL_events.h>
#include <SDL_gamecontroller.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/input/control_mapper.h"

namespace rcvsim {

/// Adds the SDL game controller mappings in `path` (the format of gamecontrollerdb.txt) and
/// returns how many were added: 0 when the file does not exist, -1 (and a logWarning) when it
/// cannot be read or holds no mapping for this platform. Call it after
/// SDL_Init(SDL_INIT_GAMECONTROLLER) and before constructing ControlInput.
int loadGamepadMappings(const std::string& path);

/// Reads the operator's keyboard and gamepads. Keys are matched by position (scancode), so the
/// bindings mean the same keys on every layout. Needs SDL_INIT_GAMECONTROLLER for gamepads; with
/// none connected (or the subsystem not initialised) it runs on the keyboard alone. A joystick
/// that SDL does not know as a game controller is reported once through logWarning.
class ControlInput {
 public:
  /// Uses `config`'s bindings and opens every game controller already connected (warning about
  /// joysticks that are none).
  explicit ControlInput(const InputConfig& config = defaultInputConfig());
  ControlInput(const ControlInput&) = delete;
  ControlInput& operator=(const ControlInput&) = delete;
  /// Closes the game controllers it opened.
  ~ControlInput();

  /// Takes events of bound keys and controller and joystick hot-plug events and returns true;
  /// returns false for any other event (unbound keys included), which the caller handles itself.
  bool handleEvent(const SDL_Event& event);
  /// Reads the game controllers, advances the ramps by dt seconds and returns the frame. Call it
  /// once per simulation step, after the step's events were pumped.
  ControlFrame frame(double dt);
  /// How many game controllers are open.
  int connectedGamepads() const { return static_cast<int>(pads_.size()); }
  /// Rumbles every open gamepad that can, at `strength` 0..1 for `milliseconds`; does nothing
  /// when the bindings file set `[gamepad] rumble = false`.
  void rumble(double strength, int milliseconds);

 private:
  struct CloseController {
    void operator()(SDL_GameController* controller) const { SDL_GameControllerClose(controller); }
  };
  struct Pad {
    std::unique_ptr<SDL_GameController, CloseController> controller;
    SDL_JoystickID id = -1;
    std::array<bool, SDL_CONTROLLER_BUTTON_MAX> down{};  // last polled state, for edges
  };

  void openPad(int device_index);
  void closePad(SDL_JoystickID id);
  void warnNotGameController(int device_index);

  Bindings bindings_;
  ControlMapper mapper_;
  bool rumble_;
  std::unordered_map<SDL_Scancode, Action> key_actions_;
  std::array<std::optional<Action>, SDL_CONTROLLER_BUTTON_MAX> button_actions_{};
  std::unordered_set<SDL_Scancode> held_keys_;  // so repeats and stray key-ups change nothing
  std::vector<Pad> pads_;
  std::unordered_set<SDL_JoystickID> unusable_joysticks_;  // already warned about
};

}  // namespace rcvsim
