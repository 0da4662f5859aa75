// The SDL half of the input: keyboard events and game controllers in, ControlFrame out.
#pragma once

#include <SDL_events.h>
#include <SDL_gamecontroller.h>

#include <array>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/input/control_mapper.h"

namespace rcvsim {

/// Reads the operator's keyboard and gamepads. Needs SDL_INIT_GAMECONTROLLER for gamepads; with
/// none connected (or the subsystem not initialised) it runs on the keyboard alone.
class ControlInput {
 public:
  /// Uses `config`'s bindings and opens every game controller already connected.
  explicit ControlInput(const InputConfig& config = defaultInputConfig());
  ControlInput(const ControlInput&) = delete;
  ControlInput& operator=(const ControlInput&) = delete;
  /// Closes the game controllers it opened.
  ~ControlInput();

  /// Takes events of bound keys and controller hot-plug events and returns true; returns false
  /// for any other event (unbound keys included), which the caller handles itself.
  bool handleEvent(const SDL_Event& event);
  /// Reads the game controllers, advances the ramps by dt seconds and returns the frame. Call it
  /// once per simulation step, after the step's events were pumped.
  ControlFrame frame(double dt);
  /// How many game controllers are open.
  int connectedGamepads() const { return static_cast<int>(pads_.size()); }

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

  Bindings bindings_;
  ControlMapper mapper_;
  std::unordered_map<SDL_Keycode, Action> key_actions_;
  std::array<std::optional<Action>, SDL_CONTROLLER_BUTTON_MAX> button_actions_{};
  std::unordered_set<SDL_Keycode> held_keys_;  // so repeats and stray key-ups change nothing
  std::vector<Pad> pads_;
};

}  // namespace rcvsim
