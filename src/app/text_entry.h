// Typing into a field of the window's screens (a trainee's name, an instructor's notes): SDL's
// text events, which give what the desktop's keyboard layout and input method type, not keys.
#pragma once

#include <SDL.h>

#include <string>

namespace rcvsim {

/// What a key did to the field besides typing.
struct TextEntryKeys {
  bool confirm = false;  ///< Return or keypad Enter
  bool back = false;     ///< Escape
};

/// Types `event` into `text` (at most `max_bytes`, no control characters; Backspace takes the
/// last character off, not its last byte); returns what it did besides.
TextEntryKeys typeInto(const SDL_Event& event, std::string& text, size_t max_bytes);

}  // namespace rcvsim
