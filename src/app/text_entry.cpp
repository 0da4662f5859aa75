#include "text_entry.h"

namespace rcvsim {

namespace {

// the last UTF-8 character of `text` taken off, not its last byte
void eraseLastCharacter(std::string& text) {
  while (!text.empty()) {
    const unsigned char c = static_cast<unsigned char>(text.back());
    text.pop_back();
    if ((c & 0xC0) != 0x80) break;  // not a continuation byte: the character's first
  }
}

}  // namespace

TextEntryKeys typeInto(const SDL_Event& event, std::string& text, size_t max_bytes) {
  TextEntryKeys keys;
  if (event.type == SDL_TEXTINPUT) {
    for (const char* c = event.text.text; *c; ++c)
      if (static_cast<unsigned char>(*c) >= 0x20 && text.size() < max_bytes) text += *c;
  } else if (event.type == SDL_KEYDOWN) {
    const SDL_Keycode key = event.key.keysym.sym;
    if (key == SDLK_BACKSPACE) eraseLastCharacter(text);
    keys.confirm = key == SDLK_RETURN || key == SDLK_KP_ENTER;
    keys.back = key == SDLK_ESCAPE;
  }
  return keys;
}

}  // namespace rcvsim
