#include "rcvsim/input/control_mapper.h"

#include <gtest/gtest.h>

namespace rcvsim {
namespace {

constexpr double kDt = 1.0 / 60.0;

TEST(ControlMapper, AtRest) {
  ControlMapper mapper;
  EXPECT_EQ(mapper.frame(kDt), ControlFrame{});
}

TEST(ControlMapper, HeldThrottleReachesFullInTheConfiguredRiseTime) {
  InputSettings settings;
  settings.throttle = {0.5, 0.25};
  ControlMapper mapper(settings);
  mapper.press(Action::ThrottleForward);
  for (int step = 1; step < 30; ++step) ASSERT_LT(mapper.frame(kDt).throttle, 1.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, 1.0f);
  mapper.release(Action::ThrottleForward);
  for (int step = 1; step < 15; ++step) ASSERT_GT(mapper.frame(kDt).throttle, 0.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, 0.0f);
}

TEST(ControlMapper, SteeringUsesItsOwnRamp) {
  ControlMapper mapper;  // steering 0.5 s rise, 0.3 s fall
  mapper.press(Action::SteerLeft);
  for (int step = 1; step < 30; ++step) ASSERT_GT(mapper.frame(kDt).steering, -1.0f);
  const ControlFrame full = mapper.frame(kDt);
  EXPECT_EQ(full.steering, -1.0f);
  EXPECT_EQ(full.throttle, 0.0f);
  mapper.release(Action::SteerLeft);
  for (int step = 1; step < 18; ++step) ASSERT_LT(mapper.frame(kDt).steering, 0.0f);
  EXPECT_EQ(mapper.frame(kDt).steering, 0.0f);
}

TEST(ControlMapper, OppositeKeyReversesThroughZero) {
  ControlMapper mapper;  // throttle 1.0 s rise, 0.5 s fall
  mapper.press(Action::ThrottleForward);
  mapper.frame(1.0);
  mapper.release(Action::ThrottleForward);
  mapper.press(Action::ThrottleBack);
  EXPECT_FLOAT_EQ(mapper.frame(0.25).throttle, 0.5f);
  EXPECT_FLOAT_EQ(mapper.frame(0.25).throttle, 0.0f);
  EXPECT_FLOAT_EQ(mapper.frame(0.5).throttle, -0.5f);
  EXPECT_EQ(mapper.frame(0.5).throttle, -1.0f);
}

TEST(ControlMapper, BothDirectionsHeldCancel) {
  ControlMapper mapper;
  mapper.press(Action::SteerLeft);
  mapper.press(Action::SteerRight);
  EXPECT_EQ(mapper.frame(1.0).steering, 0.0f);
}

TEST(ControlMapper, TwoSourcesOnOneActionAreCounted) {
  ControlMapper mapper;
  mapper.press(Action::ThrottleForward);  // W
  mapper.press(Action::ThrottleForward);  // Up
  mapper.release(Action::ThrottleForward);
  EXPECT_EQ(mapper.frame(1.0).throttle, 1.0f);  // still held by the other key
  mapper.release(Action::ThrottleForward);
  mapper.release(Action::ThrottleForward);  // unmatched release is ignored
  EXPECT_EQ(mapper.frame(0.5).throttle, 0.0f);
  mapper.press(Action::ThrottleForward);
  EXPECT_GT(mapper.frame(kDt).throttle, 0.0f);
}

TEST(ControlMapper, SecondSourceOnAHeldActionIsNoNewPress) {
  ControlMapper mapper;
  mapper.press(Action::NextCamera);  // C
  mapper.press(Action::HandbrakeToggle);
  EXPECT_EQ(mapper.frame(kDt).buttons, kButtonNextCamera);
  mapper.press(Action::NextCamera);  // Tab while C is still down
  mapper.press(Action::HandbrakeToggle);
  const ControlFrame frame = mapper.frame(kDt);
  EXPECT_EQ(frame.buttons, 0u);
  EXPECT_TRUE(frame.handbrake);
}

TEST(ControlMapper, MomentaryButtonIsReportedOnce) {
  ControlMapper mapper;
  mapper.press(Action::Tow);
  EXPECT_EQ(mapper.frame(kDt).buttons, kButtonTow);
  EXPECT_EQ(mapper.frame(kDt).buttons, 0u);  // still held: no new press
  mapper.release(Action::Tow);
  EXPECT_EQ(mapper.frame(kDt).buttons, 0u);
  mapper.press(Action::Tow);
  mapper.press(Action::Quit);
  EXPECT_EQ(mapper.frame(kDt).buttons, kButtonTow | kButtonQuit);
}

TEST(ControlMapper, EveryMomentaryActionHasItsBit) {
  const std::pair<Action, uint32_t> pairs[] = {
      {Action::NextCamera, kButtonNextCamera},
      {Action::PrevCamera, kButtonPrevCamera},
      {Action::Tow, kButtonTow},
      {Action::Carry, kButtonCarry},
      {Action::ToggleStats, kButtonToggleStats},
      {Action::Mute, kButtonMute},
      {Action::Pause, kButtonPause},
      {Action::ResetVehicle, kButtonResetVehicle},
      {Action::Quit, kButtonQuit},
  };
  for (const auto& [action, bit] : pairs) {
    ControlMapper mapper;
    mapper.press(action);
    EXPECT_EQ(mapper.frame(kDt).buttons, bit) << actionName(action);
  }
}

TEST(ControlMapper, GearAndHandbrakeToggleOnPressAndStay) {
  ControlMapper mapper;
  mapper.press(Action::GearToggle);
  mapper.press(Action::HandbrakeToggle);
  ControlFrame frame = mapper.frame(kDt);
  EXPECT_EQ(frame.gear, Gear::Low);
  EXPECT_TRUE(frame.handbrake);
  EXPECT_EQ(frame.buttons, 0u);
  mapper.release(Action::GearToggle);
  mapper.release(Action::HandbrakeToggle);
  frame = mapper.frame(kDt);
  EXPECT_EQ(frame.gear, Gear::Low);
  EXPECT_TRUE(frame.handbrake);
  mapper.press(Action::GearToggle);
  mapper.press(Action::HandbrakeToggle);
  frame = mapper.frame(kDt);
  EXPECT_EQ(frame.gear, Gear::Normal);
  EXPECT_FALSE(frame.handbrake);
}

TEST(ControlMapper, DroppedPressesNeitherToggleNorFire) {
  ControlMapper mapper;
  mapper.press(Action::GearToggle);  // pressed in a menu
  mapper.press(Action::HandbrakeToggle);
  mapper.press(Action::Tow);
  mapper.press(Action::Pause);
  mapper.dropPresses();
  EXPECT_EQ(mapper.frame(kDt), ControlFrame{});
  // still held from the menu: no new press, the release changes nothing
  mapper.press(Action::GearToggle);
  mapper.release(Action::GearToggle);
  mapper.release(Action::GearToggle);
  mapper.release(Action::Tow);
  EXPECT_EQ(mapper.frame(kDt), ControlFrame{});
  mapper.press(Action::GearToggle);  // a press after the menu counts again
  EXPECT_EQ(mapper.frame(kDt).gear, Gear::Low);
}

TEST(ControlMapper, DroppingKeepsTogglesOfEarlierFramesAndUndoesPairs) {
  ControlMapper mapper;
  mapper.press(Action::HandbrakeToggle);
  mapper.release(Action::HandbrakeToggle);
  EXPECT_TRUE(mapper.frame(kDt).handbrake);  // set while driving
  mapper.press(Action::HandbrakeToggle);     // released, then set again, in the menu
  mapper.release(Action::HandbrakeToggle);
  mapper.press(Action::HandbrakeToggle);
  mapper.press(Action::GearToggle);
  mapper.dropPresses();
  const ControlFrame frame = mapper.frame(kDt);
  EXPECT_TRUE(frame.handbrake);
  EXPECT_EQ(frame.gear, Gear::Normal);
}

TEST(ControlMapper, HeldThrottleKeepsRampingAcrossDroppedPresses) {
  ControlMapper mapper;  // throttle 1.0 s rise
  mapper.press(Action::ThrottleForward);
  EXPECT_FLOAT_EQ(mapper.frame(0.25).throttle, 0.25f);
  mapper.press(Action::SteerRight);  // pressed in the menu and still held on resume
  mapper.dropPresses();
  const ControlFrame frame = mapper.frame(0.25);
  EXPECT_FLOAT_EQ(frame.throttle, 0.5f);
  EXPECT_GT(frame.steering, 0.0f);
}

TEST(ControlMapper, GamepadAxisInsideDeadZoneLeavesTheKeyboardRamp) {
  ControlMapper mapper;
  mapper.press(Action::ThrottleForward);
  mapper.gamepadAxis(AnalogTarget::Throttle, 0.1f);
  EXPECT_FLOAT_EQ(mapper.frame(0.5).throttle, 0.5f);
}

TEST(ControlMapper, GamepadAxisOutsideDeadZoneOverridesTheKeyboard) {
  ControlMapper mapper;
  mapper.press(Action::ThrottleForward);
  mapper.gamepadAxis(AnalogTarget::Throttle, -1.0f);
  EXPECT_EQ(mapper.frame(0.5).throttle, -1.0f);
  // readings last one frame; the keyboard ramp kept running underneath
  EXPECT_FLOAT_EQ(mapper.frame(0.25).throttle, 0.75f);
}

TEST(ControlMapper, TriggersAreForwardMinusBack) {
  ControlMapper mapper;
  mapper.gamepadAxis(AnalogTarget::ThrottleForward, 1.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, 1.0f);
  mapper.gamepadAxis(AnalogTarget::ThrottleBack, 1.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, -1.0f);
  mapper.gamepadAxis(AnalogTarget::ThrottleForward, 1.0f);
  mapper.gamepadAxis(AnalogTarget::ThrottleBack, 1.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, 0.0f);
}

TEST(ControlMapper, LargerOfStickAndTriggersWins) {
  ControlMapper mapper;
  mapper.gamepadAxis(AnalogTarget::ThrottleForward, 0.575f);  // 0.5 after the dead zone
  mapper.gamepadAxis(AnalogTarget::Throttle, -1.0f);
  EXPECT_EQ(mapper.frame(kDt).throttle, -1.0f);
  mapper.gamepadAxis(AnalogTarget::ThrottleForward, 1.0f);
  mapper.gamepadAxis(AnalogTarget::Throttle, -0.575f);
  EXPECT_EQ(mapper.frame(kDt).throttle, 1.0f);
}

TEST(ControlMapper, HalfAxisIgnoresItsOtherSide) {
  ControlMapper mapper;
  mapper.gamepadAxis(AnalogTarget::SteerRight, -1.0f);  // e.g. the left half of a stick
  EXPECT_EQ(mapper.frame(kDt).steering, 0.0f);
  mapper.gamepadAxis(AnalogTarget::SteerLeft, 1.0f);
  EXPECT_EQ(mapper.frame(kDt).steering, -1.0f);
}

TEST(ControlMapper, StrongestOfSeveralAxesOnOneTargetWins) {
  ControlMapper mapper;
  mapper.gamepadAxis(AnalogTarget::Steering, 1.0f);  // first pad
  mapper.gamepadAxis(AnalogTarget::Steering, 0.0f);  // second pad at rest
  EXPECT_EQ(mapper.frame(kDt).steering, 1.0f);
}

}  // namespace
}  // namespace rcvsim
