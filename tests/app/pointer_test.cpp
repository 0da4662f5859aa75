// The pointer as the window's UI frames see it: ImGui 1.86 reads the button once a frame, so a
// click quicker than a frame (a tap, xdotool's click, a slow frame) must still show as down for
// one frame, and a press held over frames as held.
#include <SDL.h>
#include <gtest/gtest.h>

#include "screens.h"

namespace rcvsim {
namespace {

SDL_Event buttonEvent(bool down, int x, int y) {
  SDL_Event e{};
  e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.x = x;
  e.button.y = y;
  return e;
}

TEST(Pointer, AClickQuickerThanAFrameIsDownForOneFrame) {
  UiInput input;
  trackPointer(buttonEvent(true, 100, 50), nullptr, 1280, 720, input);
  trackPointer(buttonEvent(false, 100, 50), nullptr, 1280, 720, input);
  // the frame that takes these events sees the button down, where it was pressed
  EXPECT_TRUE(input.pointer_down);
  EXPECT_FLOAT_EQ(input.pointer_x, 100);
  pointerFramed(input);
  // and the next frame sees it up: a click
  EXPECT_FALSE(input.pointer_down);
}

TEST(Pointer, APressHeldOverFramesStaysDownUntilItsRelease) {
  UiInput input;
  trackPointer(buttonEvent(true, 10, 10), nullptr, 1280, 720, input);
  pointerFramed(input);
  EXPECT_TRUE(input.pointer_down);
  pointerFramed(input);
  EXPECT_TRUE(input.pointer_down);
  trackPointer(buttonEvent(false, 12, 10), nullptr, 1280, 720, input);
  EXPECT_FALSE(input.pointer_down);  // a release in a later frame takes effect at once
  EXPECT_FLOAT_EQ(input.pointer_x, 12);
}

}  // namespace
}  // namespace rcvsim
