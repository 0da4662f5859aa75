#include "options.h"

#include <charconv>

namespace rcvsim {

namespace {

template <typename T>
bool parseNumber(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

const char* appUsage() {
  return "usage: rcvsim [--scenario FILE] [--headless | --no-render] [--seconds S] [--size WxH]\n"
         "              [--fps F] [--audio-wav FILE] [--volume V] [--mute]\n"
         "              [--autopilot flipflop|none|script:FILE] [--screenshot FILE.png]\n"
         "              [--vehicle FILE] [--seed N] [--step-hz HZ] [--json FILE]\n"
         "              [--record FILE | --replay FILE] [--quiet]\n"
         "       rcvsim --check FILE...     validate scenario files and exit\n"
         "  Without --scenario the training yard (scenarios/training_yard.toml) is loaded.\n"
         "  A headless run ends when the scenario's objectives are met or failed, or at "
         "--seconds.\n"
         "  Without --headless a window opens and the operator drives with keyboard or gamepad\n"
         "  (bindings in assets/input/bindings.toml) until Escape or --seconds.\n"
         "  --headless renders through EGL with no display; --no-render runs physics only.\n"
         "  Every run prints distance, final pose and the state hash. --record writes the\n"
         "  control frames with the seed; --replay runs them again and checks the hash.\n";
}

Result<AppOptions> parseAppOptions(const std::vector<std::string>& args) {
  AppOptions options;
  std::vector<Error> errors;
  auto fail = [&](const std::string& flag, const std::string& message) {
    errors.push_back(Error{"", 0, 0, flag, message});
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) {
        fail(flag, "needs a value");
        return std::nullopt;
      }
      return args[++i];
    };
    if (flag == "--headless") {
      options.headless = true;
    } else if (flag == "--no-render") {
      options.no_render = true;
    } else if (flag == "--size") {
      if (auto v = value()) {
        const size_t x = v->find('x');
        if (x == std::string::npos || !parseNumber(v->substr(0, x), options.width) ||
            !parseNumber(v->substr(x + 1), options.height) || options.width < 160 ||
            options.height < 90 || options.width > 7680 || options.height > 4320)
          fail(flag, "expected WxH between 160x90 and 7680x4320, got '" + *v + "'");
      }
    } else if (flag == "--fps") {
      if (auto v = value();
          v && (!parseNumber(*v, options.fps) || options.fps < 1 || options.fps > 240))
        fail(flag, "expected frames per second in [1, 240], got '" + *v + "'");
    } else if (flag == "--screenshot") {
      if (auto v = value()) options.screenshot_path = *v;
    } else if (flag == "--quiet") {
      options.quiet = true;
    } else if (flag == "--help" || flag == "-h") {
      options.help = true;
    } else if (flag == "--seconds") {
      if (auto v = value(); v && (!parseNumber(*v, options.seconds) || !(options.seconds > 0) ||
                                  options.seconds > 86400))
        fail(flag, "expected seconds in (0, 86400], got '" + *v + "'");
    } else if (flag == "--step-hz") {
      if (auto v = value(); v && (!parseNumber(*v, options.step_hz) || options.step_hz < 30 ||
                                  options.step_hz > 2000))
        fail(flag, "expected a rate in [30, 2000] Hz, got '" + *v + "'");
    } else if (flag == "--seed") {
      if (auto v = value(); v && !parseNumber(*v, options.seed))
        fail(flag, "expected a non-negative integer, got '" + *v + "'");
      options.seed_given = true;
    } else if (flag == "--autopilot") {
      if (auto v = value()) {
        options.autopilot = *v;
        if (*v != "flipflop" && *v != "none" && v->rfind("script:", 0) != 0)
          fail(flag, "expected flipflop, none or script:FILE, got '" + *v + "'");
      }
    } else if (flag == "--json") {
      if (auto v = value()) options.json_path = *v;
    } else if (flag == "--record") {
      if (auto v = value()) options.record_path = *v;
    } else if (flag == "--replay") {
      if (auto v = value()) options.replay_path = *v;
    } else if (flag == "--scenario") {
      if (auto v = value()) options.scenario_path = *v;
    } else if (flag == "--check") {
      // every following argument up to the next flag is a file to check
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        options.check_paths.push_back(args[++i]);
      if (options.check_paths.empty()) fail(flag, "needs at least one scenario file");
    } else if (flag == "--audio-wav") {
      if (auto v = value()) options.audio_wav_path = *v;
    } else if (flag == "--volume") {
      if (auto v = value();
          v && (!parseNumber(*v, options.volume) || options.volume < 0 || options.volume > 1))
        fail(flag, "expected a volume in [0, 1], got '" + *v + "'");
    } else if (flag == "--mute") {
      options.mute = true;
    } else if (flag == "--vehicle") {
      if (auto v = value()) options.vehicle_path = *v;
    } else {
      fail(flag, "unknown option (see --help)");
    }
  }
  if (options.headless && options.no_render)
    fail("--no-render", "cannot be combined with --headless");
  if (options.screenshot_path && options.no_render)
    fail("--screenshot", "needs rendering (drop --no-render)");
  if (options.audio_wav_path && !options.headless && !options.no_render)
    fail("--audio-wav", "is for headless runs (add --headless or --no-render)");
  if (options.record_path && options.replay_path)
    fail("--replay", "cannot be combined with --record");
  if (!errors.empty()) return errors;
  return options;
}

}  // namespace rcvsim
