// Driving a session in a real window (under Xvfb) as a trainee does: synthetic SDL key events
// between frames, and the frame the window shows read back.
#pragma once

#include <SDL.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "rcvsim/hud/training_ui.h"
#include "rcvsim/render/image.h"

namespace rcvsim::test {

/// A key going down (or, with `repeat`, its auto-repeat) or up, as SDL delivers it.
inline void key(SDL_Scancode code, bool down, bool repeat = false) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.key.repeat = repeat ? 1 : 0;
  e.key.keysym.scancode = code;
  e.key.keysym.sym = SDL_GetKeyFromScancode(code);
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
}

/// A key pressed and let go between two frames.
inline void tap(SDL_Scancode code) {
  key(code, true);
  key(code, false);
}

/// A key pressed and let go with modifiers held (KMOD_LCTRL for Ctrl+S).
inline void chord(SDL_Scancode code, Uint16 mod) {
  for (const bool down : {true, false}) {
    SDL_Event e{};
    e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
    e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
    e.key.keysym.scancode = code;
    e.key.keysym.sym = SDL_GetKeyFromScancode(code);
    e.key.keysym.mod = mod;
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  }
}

/// The pointer moved to (x, y) in window pixels.
inline void pointTo(float x, float y) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.x = int(x);
  e.motion.y = int(y);
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
}

/// The left button pressed or let go at (x, y).
inline void button(float x, float y, bool down) {
  SDL_Event e{};
  e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.button.x = int(x);
  e.button.y = int(y);
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
}

/// A click at (x, y), quicker than a frame, as xdotool and a quick finger make it.
inline void click(float x, float y) {
  pointTo(x, y);
  button(x, y, true);
  button(x, y, false);
}

/// Text typed into the window, as SDL delivers it from the keyboard and the input method.
inline void type(const std::string& text) {
  SDL_Event e{};
  e.type = SDL_TEXTINPUT;
  std::snprintf(e.text.text, sizeof e.text.text, "%s", text.c_str());
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
}

/// Frames until `done` holds or `seconds` of wall time pass; false on a timeout or the
/// session's end.
template <typename S, typename Done>
bool framesUntil(S& s, Done done, double seconds) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  while (!done()) {
    if (!s.frame()) return done();
    if (std::chrono::duration<double>(Clock::now() - start).count() > seconds) return false;
  }
  return true;
}

/// Enter on the briefing, and frames until the session drives; false when it did not.
template <typename S>
bool startDriving(S& s) {
  tap(SDL_SCANCODE_RETURN);
  return framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5);
}

/// `n` frames, each of which must leave the session going.
template <typename S>
void frames(S& s, int n) {
  for (int i = 0; i < n; ++i) ASSERT_TRUE(s.frame());
}

/// The frame on screen, also written as `name` in the test's temporary folder to look at.
template <typename S>
Image shot(S& s, const char* name) {
  Image image = s.screens().renderer()->readFramebuffer();
  (void)writePng((std::filesystem::path(testing::TempDir()) / name).string(), image);
  return image;
}

}  // namespace rcvsim::test
