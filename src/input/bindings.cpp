#include "rcvsim/input/bindings.h"

#include <SDL_keyboard.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

namespace rcvsim {

namespace {

// --- "did you mean" ------------------------------------------------------------------------

// Optimal string alignment distance, case-insensitive: a swapped pair of letters costs one edit.
std::size_t editDistance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The closest candidate, if it is close enough to be a plausible typo.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& names) {
  const std::size_t limit = word.size() <= 3 ? 1 : std::max<std::size_t>(2, word.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& name : names) {
    const std::size_t distance = editDistance(word, name);
    if (distance < best_distance) {
      best_distance = distance;
      best = name;
    }
  }
  return best;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "`" : ", `") + name + "`";
  return out;
}

// " did you mean `x`?" or, with no close name, the list of valid ones. `sign` is put back in
// front of the suggestion for axis names written as "-lefty".
std::string suggest(std::string_view word, const std::vector<std::string>& names,
                    std::string_view sign = "") {
  if (auto best = closest(word, names)) {
    return "; did you mean `" + std::string(sign) + *best + "`?";
  }
  return "; expected one of " + joined(names);
}

// --- SDL names -----------------------------------------------------------------------------

const std::vector<std::string>& keyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (int code = 0; code < SDL_NUM_SCANCODES; ++code) {
      const char* name = SDL_GetScancodeName(static_cast<SDL_Scancode>(code));
      if (name[0] != '\0') out.emplace_back(name);
    }
    return out;
  }();
  return names;
}

const std::vector<std::string>& axisNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (int axis = 0; axis < SDL_CONTROLLER_AXIS_MAX; ++axis) {
      out.emplace_back(
          SDL_GameControllerGetStringForAxis(static_cast<SDL_GameControllerAxis>(axis)));
    }
    return out;
  }();
  return names;
}

const std::vector<std::string>& buttonNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (int button = 0; button < SDL_CONTROLLER_BUTTON_MAX; ++button) {
      out.emplace_back(
          SDL_GameControllerGetStringForButton(static_cast<SDL_GameControllerButton>(button)));
    }
    return out;
  }();
  return names;
}

std::vector<std::string> actionNames() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kActionCount; ++i) {
    out.emplace_back(actionName(static_cast<Action>(i)));
  }
  return out;
}

std::vector<std::string> analogTargetNames() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kAnalogTargetCount; ++i) {
    out.emplace_back(analogTargetName(static_cast<AnalogTarget>(i)));
  }
  return out;
}

// --- the parser ----------------------------------------------------------------------------

// One binding as written, kept with its place in the file for the conflict check.
struct Entry {
  int code = 0;
  std::string text;
  toml::source_region where;
  std::string field;
};
using ExplicitEntries = std::array<std::optional<std::vector<Entry>>, kActionCount>;

class Parser {
 public:
  explicit Parser(std::string_view file) : file_(file) {}

  InputConfig config = defaultInputConfig();
  std::vector<Error> errors;

  void root(const toml::table& table) {
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      if (name == "ramp") {
        if (const toml::table* t = asTable(node, name)) ramp(*t);
      } else if (name == "keyboard") {
        if (const toml::table* t = asTable(node, name)) keyboard(*t);
      } else if (name == "gamepad") {
        if (const toml::table* t = asTable(node, name)) gamepad(*t);
      } else {
        unknown(key, "", "section", {"ramp", "keyboard", "gamepad"});
      }
    }
  }

 private:
  void error(const toml::source_region& where, std::string field, std::string message) {
    errors.push_back(Error{file_, static_cast<int>(where.begin.line),
                           static_cast<int>(where.begin.column), std::move(field),
                           std::move(message)});
  }

  void unknown(const toml::key& key, const std::string& prefix, std::string_view what,
               const std::vector<std::string>& names) {
    const std::string name(key.str());
    error(key.source(), prefix + name,
          "unknown " + std::string(what) + " `" + name + "`" + suggest(name, names));
  }

  std::string typeOf(const toml::node& node) {
    std::ostringstream out;
    out << node.type();
    return out.str();
  }

  const toml::table* asTable(const toml::node& node, const std::string& field) {
    if (const toml::table* table = node.as_table()) return table;
    error(node.source(), field, "expected a table, got " + typeOf(node));
    return nullptr;
  }

  // A number in [low, high] written as an integer or a float.
  template <typename T>
  void number(const toml::node& node, const std::string& field, double low, double high,
              std::string_view unit, T& out) {
    const std::optional<double> value =
        node.is_number() ? node.value<double>() : std::optional<double>();
    if (!value) {
      error(node.source(), field,
            "expected a number" + (unit.empty() ? "" : " of " + std::string(unit)) + ", got " +
                typeOf(node));
    } else if (!(*value >= low && *value <= high)) {  // written so that NaN fails too
      std::ostringstream message;
      message << "must be between " << low << " and " << high << (unit.empty() ? "" : " ") << unit
              << ", got " << *value;
      error(node.source(), field, message.str());
    } else {
      out = static_cast<T>(*value);
    }
  }

  // Calls `each(text, element, element_field)` for every string of a list of names.
  void names(
      const toml::node& node, const std::string& field, std::string_view example,
      const std::function<void(const std::string&, const toml::node&, const std::string&)>& each) {
    const toml::array* array = node.as_array();
    if (array == nullptr) {
      error(node.source(), field,
            "expected a list of names, e.g. " + std::string(example) + ", got " + typeOf(node));
      return;
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = (*array)[i];
      const std::string element_field = field + "[" + std::to_string(i) + "]";
      if (const auto* text = element.as_string()) {
        each(text->get(), element, element_field);
      } else {
        error(element.source(), element_field, "expected a name in quotes, got " + typeOf(element));
      }
    }
  }

  std::optional<Action> action(const toml::key& key, const std::string& prefix) {
    for (std::size_t i = 0; i < kActionCount; ++i) {
      if (key.str() == actionName(static_cast<Action>(i))) return static_cast<Action>(i);
    }
    unknown(key, prefix, "action", actionNames());
    return std::nullopt;
  }

  void ramp(const toml::table& table) {
    InputSettings& s = config.settings;
    const std::map<std::string, double*> fields = {
        {"throttle_rise", &s.throttle.rise_s},
        {"throttle_fall", &s.throttle.fall_s},
        {"steering_rise", &s.steering.rise_s},
        {"steering_fall", &s.steering.fall_s},
    };
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      if (auto it = fields.find(name); it != fields.end()) {
        number(node, "ramp." + name, 0.0, 10.0, "seconds", *it->second);
      } else {
        unknown(key, "ramp.", "setting",
                {"throttle_rise", "throttle_fall", "steering_rise", "steering_fall"});
      }
    }
  }

  void keyboard(const toml::table& table) {
    ExplicitEntries entries;
    for (auto&& [key, node] : table) {
      const std::optional<Action> act = action(key, "keyboard.");
      if (!act) continue;
      const std::string field = "keyboard." + std::string(key.str());
      std::vector<Entry>& list = entries[index(*act)].emplace();
      names(node, field, R"(["W", "Up"])",
            [&](const std::string& text, const toml::node& element, const std::string& at) {
              const SDL_Keycode code = SDL_GetKeyFromName(text.c_str());
              if (code == SDLK_UNKNOWN) {
                error(element.source(), at,
                      "unknown key name `" + text + "`" + keySuggestion(text));
              } else {
                list.push_back(Entry{code, text, element.source(), at});
              }
            });
    }
    applyEntries(entries, "keyboard.", "key", config.bindings.keys);
  }

  static std::string keySuggestion(const std::string& text) {
    if (auto best = closest(text, keyNames())) return "; did you mean `" + *best + "`?";
    return R"( (use SDL key names such as "W", "Space", "Left Shift", "F3", "Keypad 8"))";
  }

  void gamepad(const toml::table& table) {
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      if (name == "dead_zone") {
        number(node, "gamepad.dead_zone", 0.0, 0.95, "", config.settings.dead_zone);
      } else if (name == "axes") {
        if (const toml::table* t = asTable(node, "gamepad.axes")) axes(*t);
      } else if (name == "buttons") {
        if (const toml::table* t = asTable(node, "gamepad.buttons")) buttons(*t);
      } else {
        unknown(key, "gamepad.", "setting", {"dead_zone", "axes", "buttons"});
      }
    }
  }

  void axes(const toml::table& table) {
    for (auto&& [key, node] : table) {
      std::optional<AnalogTarget> target;
      for (std::size_t i = 0; i < kAnalogTargetCount; ++i) {
        if (key.str() == analogTargetName(static_cast<AnalogTarget>(i))) {
          target = static_cast<AnalogTarget>(i);
        }
      }
      if (!target) {
        unknown(key, "gamepad.axes.", "analog target", analogTargetNames());
        continue;
      }
      std::vector<AxisBinding>& list = config.bindings.axes[index(*target)];
      list.clear();
      names(node, "gamepad.axes." + std::string(key.str()), R"(["-lefty"])",
            [&](const std::string& text, const toml::node& element, const std::string& at) {
              const bool signed_name = !text.empty() && (text[0] == '-' || text[0] == '+');
              const std::string bare = signed_name ? text.substr(1) : text;
              const SDL_GameControllerAxis axis = SDL_GameControllerGetAxisFromString(bare.c_str());
              if (axis == SDL_CONTROLLER_AXIS_INVALID) {
                error(element.source(), at,
                      "unknown gamepad axis `" + text + "`" +
                          suggest(bare, axisNames(), text.substr(0, text.size() - bare.size())));
              } else {
                list.push_back(AxisBinding{axis, signed_name && text[0] == '-'});
              }
            });
    }
  }

  void buttons(const toml::table& table) {
    ExplicitEntries entries;
    for (auto&& [key, node] : table) {
      const std::optional<Action> act = action(key, "gamepad.buttons.");
      if (!act) continue;
      std::vector<Entry>& list = entries[index(*act)].emplace();
      names(node, "gamepad.buttons." + std::string(key.str()), R"(["a"])",
            [&](const std::string& text, const toml::node& element, const std::string& at) {
              const SDL_GameControllerButton button =
                  SDL_GameControllerGetButtonFromString(text.c_str());
              if (button == SDL_CONTROLLER_BUTTON_INVALID) {
                error(element.source(), at,
                      "unknown gamepad button `" + text + "`" + suggest(text, buttonNames()));
              } else {
                list.push_back(Entry{button, text, element.source(), at});
              }
            });
    }
    applyEntries(entries, "gamepad.buttons.", "button", config.bindings.buttons);
  }

  // Replaces the defaults of the actions the file lists, and reports a control bound twice. A
  // conflict is reported on the later entry in the file; a default it collides with is named so
  // that the operator knows which line to change.
  template <typename Code>
  void applyEntries(const ExplicitEntries& entries, const std::string& prefix,
                    std::string_view what, std::array<std::vector<Code>, kActionCount>& out) {
    struct Owner {
      Action action;
      bool is_default;
    };
    std::map<int, Owner> owners;
    std::vector<std::pair<Action, const Entry*>> in_file;
    for (std::size_t i = 0; i < kActionCount; ++i) {
      const Action act = static_cast<Action>(i);
      if (!entries[i]) {
        for (Code code : out[i]) owners.emplace(static_cast<int>(code), Owner{act, true});
        continue;
      }
      out[i].clear();
      for (const Entry& entry : *entries[i]) in_file.emplace_back(act, &entry);
    }
    std::sort(in_file.begin(), in_file.end(), [](const auto& a, const auto& b) {
      const toml::source_position& pa = a.second->where.begin;
      const toml::source_position& pb = b.second->where.begin;
      return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
    });
    for (const auto& [act, entry] : in_file) {
      const auto [it, inserted] = owners.emplace(entry->code, Owner{act, false});
      if (inserted) {
        out[index(act)].push_back(static_cast<Code>(entry->code));
        continue;
      }
      const std::string owner(actionName(it->second.action));
      std::string message =
          std::string(what) + " `" + entry->text + "` is already bound to `" + owner + "`";
      if (it->second.is_default) {
        message += " by default; set `" + prefix + owner + "` to free it";
      }
      error(entry->where, entry->field, message);
    }
  }

  std::string file_;
};

}  // namespace

InputConfig defaultInputConfig() {
  InputConfig config;
  Bindings& b = config.bindings;
  const auto keys = [&](Action action, std::vector<SDL_Keycode> codes) {
    b.keys[index(action)] = std::move(codes);
  };
  keys(Action::ThrottleForward, {SDLK_w, SDLK_UP});
  keys(Action::ThrottleBack, {SDLK_s, SDLK_DOWN});
  keys(Action::SteerLeft, {SDLK_a, SDLK_LEFT});
  keys(Action::SteerRight, {SDLK_d, SDLK_RIGHT});
  keys(Action::GearToggle, {SDLK_g});
  keys(Action::HandbrakeToggle, {SDLK_SPACE});
  keys(Action::NextCamera, {SDLK_c, SDLK_TAB});
  keys(Action::PrevCamera, {SDLK_v});
  keys(Action::Tow, {SDLK_t});
  keys(Action::Carry, {SDLK_e});
  keys(Action::ToggleStats, {SDLK_F3});
  keys(Action::Mute, {SDLK_m});
  keys(Action::Quit, {SDLK_ESCAPE});

  const auto buttons = [&](Action action, std::vector<SDL_GameControllerButton> list) {
    b.buttons[index(action)] = std::move(list);
  };
  buttons(Action::GearToggle, {SDL_CONTROLLER_BUTTON_B});
  buttons(Action::HandbrakeToggle, {SDL_CONTROLLER_BUTTON_A});
  buttons(Action::NextCamera, {SDL_CONTROLLER_BUTTON_RIGHTSHOULDER});
  buttons(Action::PrevCamera, {SDL_CONTROLLER_BUTTON_LEFTSHOULDER});
  buttons(Action::Tow, {SDL_CONTROLLER_BUTTON_X});
  buttons(Action::Carry, {SDL_CONTROLLER_BUTTON_Y});
  buttons(Action::ToggleStats, {SDL_CONTROLLER_BUTTON_BACK});
  buttons(Action::Quit, {SDL_CONTROLLER_BUTTON_START});

  b.axes[index(AnalogTarget::Throttle)] = {{SDL_CONTROLLER_AXIS_LEFTY, true}};  // stick up = +
  b.axes[index(AnalogTarget::Steering)] = {{SDL_CONTROLLER_AXIS_LEFTX, false}};
  b.axes[index(AnalogTarget::ThrottleForward)] = {{SDL_CONTROLLER_AXIS_TRIGGERRIGHT, false}};
  b.axes[index(AnalogTarget::ThrottleBack)] = {{SDL_CONTROLLER_AXIS_TRIGGERLEFT, false}};
  return config;
}

Result<InputConfig> parseInputConfig(std::string_view toml_text, std::string_view file_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file_name);
  } catch (const toml::parse_error& e) {
    return Error{std::string(file_name), static_cast<int>(e.source().begin.line),
                 static_cast<int>(e.source().begin.column), "", std::string(e.description())};
  }
  Parser parser(file_name);
  parser.root(root);
  if (parser.errors.empty()) return std::move(parser.config);
  std::stable_sort(parser.errors.begin(), parser.errors.end(), [](const Error& a, const Error& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return std::move(parser.errors);
}

Result<InputConfig> loadInputConfig(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, 0, "", "cannot open the bindings file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseInputConfig(text.str(), path);
}

}  // namespace rcvsim
