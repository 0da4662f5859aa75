// ControlInput against real SDL: synthesised keyboard events, and a headless virtual game
// controller (SDL_JoystickAttachVirtualEx) read through the GameController API.
#include "rcvsim/input/control_input.h"

#include <SDL.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace rcvsim {
namespace {

constexpr double kDt = 1.0 / 60.0;

SDL_Event keyEvent(Uint32 type, SDL_Keycode key, Uint8 repeat = 0) {
  SDL_Event event{};
  event.type = type;
  event.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
  event.key.repeat = repeat;
  event.key.keysym.sym = key;
  return event;
}

TEST(ControlInputKeyboard, KeysDriveTheRampsAndButtons) {
  ControlInput input;  // SDL not initialised: keyboard only, no controllers
  EXPECT_EQ(input.connectedGamepads(), 0);
  EXPECT_TRUE(input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_w)));
  EXPECT_TRUE(input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_t)));
  const ControlFrame first = input.frame(0.5);
  EXPECT_FLOAT_EQ(first.throttle, 0.5f);
  EXPECT_EQ(first.buttons, kButtonTow);
  EXPECT_TRUE(input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_t, 1)));  // auto-repeat
  EXPECT_EQ(input.frame(kDt).buttons, 0u);
  EXPECT_FALSE(input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_F12)));  // not bound: caller's
}

TEST(ControlInputKeyboard, TwoKeysOnOneActionAndRepeats) {
  ControlInput input;
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_w));
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_w, 1));
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_UP));
  input.handleEvent(keyEvent(SDL_KEYUP, SDLK_w));
  EXPECT_EQ(input.frame(1.0).throttle, 1.0f);  // Up still held
  input.handleEvent(keyEvent(SDL_KEYUP, SDLK_UP));
  input.handleEvent(keyEvent(SDL_KEYUP, SDLK_UP));  // stray key-up
  EXPECT_EQ(input.frame(0.5).throttle, 0.0f);
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_s));
  EXPECT_LT(input.frame(kDt).throttle, 0.0f);
}

TEST(ControlInputKeyboard, SpaceTogglesTheHandbrakeGTheGear) {
  ControlInput input;
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_SPACE));
  input.handleEvent(keyEvent(SDL_KEYUP, SDLK_SPACE));
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_g));
  ControlFrame frame = input.frame(kDt);
  EXPECT_TRUE(frame.handbrake);
  EXPECT_EQ(frame.gear, Gear::Low);
  input.handleEvent(keyEvent(SDL_KEYDOWN, SDLK_SPACE));
  frame = input.frame(kDt);
  EXPECT_FALSE(frame.handbrake);
  EXPECT_EQ(frame.gear, Gear::Low);
}

// SDL with the game controller subsystem and no real devices or display.
class VirtualGamepad : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    ASSERT_EQ(SDL_Init(SDL_INIT_GAMECONTROLLER), 0) << SDL_GetError();
    drain();
  }
  void TearDown() override {
    for (SDL_GameController* controller : opened_) SDL_GameControllerClose(controller);
    SDL_Quit();
  }

  // Attaches a virtual controller with the full standard layout; returns its device index.
  static int attach() {
    SDL_VirtualJoystickDesc desc;
    SDL_zero(desc);
    desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    desc.naxes = SDL_CONTROLLER_AXIS_MAX;
    desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    return SDL_JoystickAttachVirtualEx(&desc);
  }

  // The test's own handle on the device, for setting its virtual state.
  SDL_GameController* open(int device_index) {
    SDL_GameController* controller = SDL_GameControllerOpen(device_index);
    if (controller != nullptr) opened_.push_back(controller);
    return controller;
  }

  static void setAxis(SDL_GameController* c, SDL_GameControllerAxis axis, Sint16 value) {
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(SDL_GameControllerGetJoystick(c), axis, value), 0);
  }
  static void setButton(SDL_GameController* c, SDL_GameControllerButton button, bool down) {
    ASSERT_EQ(SDL_JoystickSetVirtualButton(SDL_GameControllerGetJoystick(c), button, down), 0);
  }

  // Pumps the queue, handing every event to `input` (or dropping them).
  static void drain(ControlInput* input = nullptr) {
    SDL_Event event;
    while (SDL_PollEvent(&event) != 0) {
      if (input != nullptr) input->handleEvent(event);
    }
  }

  std::vector<SDL_GameController*> opened_;
};

TEST_F(VirtualGamepad, ValuesReadBackExactlyThroughTheGameControllerApi) {
  const int device = attach();
  ASSERT_GE(device, 0) << SDL_GetError();
  ASSERT_TRUE(SDL_IsGameController(device));
  SDL_GameController* pad = open(device);
  ASSERT_NE(pad, nullptr) << SDL_GetError();

  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, -12345);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTY, 32767);
  setAxis(pad, SDL_CONTROLLER_AXIS_RIGHTX, -32768);
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);  // fully pulled
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERLEFT, -32768);  // at rest
  setButton(pad, SDL_CONTROLLER_BUTTON_X, true);
  SDL_GameControllerUpdate();

  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_LEFTX), -12345);
  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_LEFTY), 32767);
  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_RIGHTX), -32768);
  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_RIGHTY), 0);
  // a trigger maps the joystick's full range onto 0..32767
  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERRIGHT), 32767);
  EXPECT_EQ(SDL_GameControllerGetAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERLEFT), 0);
  EXPECT_EQ(SDL_GameControllerGetButton(pad, SDL_CONTROLLER_BUTTON_X), 1);
  EXPECT_EQ(SDL_GameControllerGetButton(pad, SDL_CONTROLLER_BUTTON_A), 0);
}

TEST_F(VirtualGamepad, ControllerAlreadyConnectedIsOpenedAtConstruction) {
  ASSERT_GE(attach(), 0) << SDL_GetError();
  ControlInput input;
  EXPECT_EQ(input.connectedGamepads(), 1);
  drain(&input);  // the queued added event must not open it twice
  EXPECT_EQ(input.connectedGamepads(), 1);
}

TEST_F(VirtualGamepad, FrameMapsTriggersSticksAndButtons) {
  ControlInput input;
  const int device = attach();
  ASSERT_GE(device, 0) << SDL_GetError();
  drain(&input);
  ASSERT_EQ(input.connectedGamepads(), 1);
  SDL_GameController* pad = open(device);
  ASSERT_NE(pad, nullptr) << SDL_GetError();

  // at rest: nothing moves
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt), ControlFrame{});

  // right trigger fully pulled: full forward at once, no ramp
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).throttle, 1.0f);

  // left trigger too: forward minus back; the stick pushed further up wins
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, -32768);
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERLEFT, 32767);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).throttle, -1.0f);
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERLEFT, -32768);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTY, -32768);  // stick fully up is forward
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).throttle, 1.0f);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTY, 0);

  // left stick X: inside the dead zone nothing, full right is +1, full left -1
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, 3000);  // 0.09 of travel
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).steering, 0.0f);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, 32767);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).steering, 1.0f);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, -32768);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).steering, -1.0f);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, 5500);  // just outside the 0.15 dead zone
  SDL_GameControllerUpdate();
  const float small = input.frame(kDt).steering;
  EXPECT_GT(small, 0.0f);
  EXPECT_LT(small, 0.03f);
  setAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, 0);

  // X (tow) is momentary: once on the press, not again while held
  setButton(pad, SDL_CONTROLLER_BUTTON_X, true);
  SDL_GameControllerUpdate();
  const ControlFrame pressed = input.frame(kDt);
  EXPECT_EQ(pressed.buttons, kButtonTow);
  EXPECT_EQ(pressed.steering, 0.0f);
  EXPECT_EQ(input.frame(kDt).buttons, 0u);
  setButton(pad, SDL_CONTROLLER_BUTTON_X, false);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).buttons, 0u);
  setButton(pad, SDL_CONTROLLER_BUTTON_X, true);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).buttons, kButtonTow);

  // A (handbrake) toggles on each press and keeps its state while released
  setButton(pad, SDL_CONTROLLER_BUTTON_A, true);
  SDL_GameControllerUpdate();
  EXPECT_TRUE(input.frame(kDt).handbrake);
  setButton(pad, SDL_CONTROLLER_BUTTON_A, false);
  SDL_GameControllerUpdate();
  EXPECT_TRUE(input.frame(kDt).handbrake);
  setButton(pad, SDL_CONTROLLER_BUTTON_A, true);
  SDL_GameControllerUpdate();
  EXPECT_FALSE(input.frame(kDt).handbrake);
}

TEST_F(VirtualGamepad, HotPlugOpensAndClosesControllers) {
  ControlInput input;
  EXPECT_EQ(input.connectedGamepads(), 0);

  const int first = attach();
  const int second = attach();
  ASSERT_GE(first, 0) << SDL_GetError();
  ASSERT_GE(second, 0) << SDL_GetError();
  drain(&input);
  EXPECT_EQ(input.connectedGamepads(), 2);

  // unplug the first: the second moves to device index 0, its instance id stays
  const SDL_JoystickID second_id = SDL_JoystickGetDeviceInstanceID(second);
  ASSERT_EQ(SDL_JoystickDetachVirtual(first), 0) << SDL_GetError();
  drain(&input);
  EXPECT_EQ(input.connectedGamepads(), 1);
  ASSERT_EQ(SDL_JoystickGetDeviceInstanceID(0), second_id);

  // the one left still drives the frame
  SDL_GameController* pad = open(0);
  ASSERT_NE(pad, nullptr) << SDL_GetError();
  setAxis(pad, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);
  SDL_GameControllerUpdate();
  EXPECT_EQ(input.frame(kDt).throttle, 1.0f);

  ASSERT_EQ(SDL_JoystickDetachVirtual(0), 0) << SDL_GetError();
  drain(&input);
  EXPECT_EQ(input.connectedGamepads(), 0);
  EXPECT_EQ(input.frame(kDt).throttle, 0.0f);  // keeps working with none
}

TEST_F(VirtualGamepad, ButtonHeldWhileUnpluggedIsReleased) {
  InputConfig config = defaultInputConfig();
  config.bindings.buttons[static_cast<std::size_t>(Action::ThrottleForward)] = {
      SDL_CONTROLLER_BUTTON_DPAD_UP};
  ControlInput input(config);
  const int device = attach();
  ASSERT_GE(device, 0) << SDL_GetError();
  drain(&input);
  SDL_GameController* pad = open(device);
  ASSERT_NE(pad, nullptr) << SDL_GetError();
  setButton(pad, SDL_CONTROLLER_BUTTON_DPAD_UP, true);
  SDL_GameControllerUpdate();
  EXPECT_FLOAT_EQ(input.frame(0.5).throttle, 0.5f);  // a button ramps like a key
  ASSERT_EQ(SDL_JoystickDetachVirtual(device), 0) << SDL_GetError();
  drain(&input);
  ASSERT_EQ(input.connectedGamepads(), 0);
  EXPECT_EQ(input.frame(0.25).throttle, 0.0f);  // released: falls instead of rising to 0.75
}

}  // namespace
}  // namespace rcvsim
