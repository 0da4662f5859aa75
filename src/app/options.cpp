#include "options.h"

#include <charconv>

#include "rcvsim/core/quote.h"
#include "rcvsim/records/records.h"
#include "rcvsim/station/station_server.h"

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
         "              [--fps F] [--audio-wav FILE] [--volume V] [--mute] [--bindings FILE]\n"
         "              [--quality low|medium|high]\n"
         "              [--autopilot flipflop|none|script:FILE] [--screenshot FILE.png]\n"
         "              [--vehicle FILE] [--seed N] [--step-hz HZ] [--json FILE]\n"
         "              [--junit FILE] [--report DIR] [--record FILE | --replay FILE]\n"
         "              [--skip-briefing] [--quiet]\n"
         "              [--trainee NAME [--course FILE [--exercise ID]]] [--records PATH|URL]\n"
         "              [--station HOST:PORT [--station-clients N]]\n"
         "       rcvsim --review FILE.rec [--headless --frames DIR [--fps N]]   after-action "
         "review\n"
         "       rcvsim --edit FILE.toml [--from yard|SCENARIO] [--size WxH]   the scenario "
         "editor\n"
         "       rcvsim --check FILE...     validate files and exit: scenarios, courses, vehicle\n"
         "                                  files, bindings, autopilot scripts and recordings\n"
         "       rcvsim score [--out PREFIX] [--jobs N] FILE.rec...   re-score recordings\n"
         "       rcvsim station-lobby --stations HOST:PORT,... [--listen HOST:PORT]   a classroom\n"
         "       rcvsim records [--records PATH|URL] list | export --format csv|json|xapi\n"
         "                      --out FILE | report --out DIR | import DIR | notes ID TEXT |\n"
         "                      delete --trainee NAME                 the training records\n"
         "  Without --scenario a window opens on the launcher (sign in, a course's exercises,\n"
         "  free practice, settings); headless, the training yard is loaded, or with --course\n"
         "  the trainee's next open exercise (--exercise names one). --trainee records every\n"
         "  attempt under that name in the records (--records, else the user's data folder).\n"
         "  A headless run ends when the scenario's objectives are met or failed, or at\n"
         "  --seconds (10 s when not given).\n"
         "  Without --headless a window opens on the scenario's briefing (Enter or gamepad A\n"
         "  starts; --skip-briefing starts at once) and the operator drives with keyboard or\n"
         "  gamepad (bindings in assets/input/bindings.toml or --bindings FILE) until they quit\n"
         "  from the pause menu (P, Escape or Start) or the end screen, or --seconds when given.\n"
         "  --headless renders through EGL with no display; --no-render runs physics only.\n"
         "  --step-hz and --seed override the scenario's own.\n"
         "  --station 127.0.0.1:8740 serves the instructor's station (docs/station-api.md): open\n"
         "  the address in a browser to watch the trainee's view and map, and to pause, reset,\n"
         "  inject faults, change the weather, send messages and take notes; a headless run then\n"
         "  goes in real time. Beyond loopback every request needs the token it prints.\n"
         "  Every run prints distance, final pose and the state hash. --json writes the run's\n"
         "  figures, objectives and events; --junit writes its objectives as a JUnit XML test\n"
         "  report (one test case per objective) for CI. --report writes the instructor's report\n"
         "  (report.json, run.rec, report.html: the score, every criterion, the map, the plots);\n"
         "  a window run writes one under runs/ unless told where. --record writes the run's\n"
         "  controls with its scenario and seed; --replay runs them again anywhere and checks\n"
         "  the hash (it takes no --scenario, --seed, --step-hz, --seconds, --vehicle or\n"
         "  --autopilot: the recording has its own). --review opens a recorded run in a window:\n"
         "  play, pause, scrub the time bar, x0.25 to x16, step, jump between events ([ ]), any\n"
         "  camera (C) or a free one (F, drag to orbit, wheel to zoom); with --headless\n"
         "  --frames DIR it writes the run as PNG frames at --fps (and DIR/run.mp4 where ffmpeg\n"
         "  is installed).\n"
         "  --edit opens a scenario in the editor's window (a new file starts from --from: the\n"
         "  empty yard, the default, or a copy of a scenario): click to select, drag to move,\n"
         "  the handles turn and resize, the Add menu places things, Ctrl+Z/Ctrl+Y undo and redo,\n"
         "  Ctrl+S saves, F5 test-drives it; with --headless --screenshot it draws one frame.\n"
         "  Exit status: 0 success (or a matching replay), 3 an objective failed, 4 time-out,\n"
         "  5 stopped before the end (quit, or --seconds ran out), 6 the vehicle could not be\n"
         "  kept stable, 2 bad input (a flag, scenario, vehicle, bindings, script or recording;\n"
         "  for --check: any file invalid), 1 an output could not be written or a replay\n"
         "  diverged.\n";
}

namespace {

// one flag: its name and what it does with its value (none for a switch)
struct Flag {
  const char* name;
  bool takes_value;
  // sets the option; returns an error message for a bad value, or empty
  std::string (*apply)(AppOptions& options, const std::string& value);
};

template <typename T>
std::string readNumber(const std::string& text, T& out, T lo, T hi, const char* expected) {
  if (parseNumber(text, out) && out >= lo && out <= hi) return "";
  return std::string("expected ") + expected + ", got " + quote(text, '\'');
}

const Flag kFlags[] = {
    {"--headless", false,
     [](AppOptions& o, const std::string&) { return o.headless = true, std::string(); }},
    {"--no-render", false,
     [](AppOptions& o, const std::string&) { return o.no_render = true, std::string(); }},
    {"--quiet", false,
     [](AppOptions& o, const std::string&) { return o.quiet = true, std::string(); }},
    {"--skip-briefing", false,
     [](AppOptions& o, const std::string&) { return o.skip_briefing = true, std::string(); }},
    {"--help", false,
     [](AppOptions& o, const std::string&) { return o.help = true, std::string(); }},
    {"-h", false, [](AppOptions& o, const std::string&) { return o.help = true, std::string(); }},
    {"--mute", false,
     [](AppOptions& o, const std::string&) { return o.mute = true, std::string(); }},
    {"--quality", true,
     [](AppOptions& o, const std::string& v) {
       const std::optional<RenderQuality> quality = renderQualityOf(v);
       if (quality) o.quality = *quality;
       return quality ? std::string() : std::string("is low, medium or high");
     }},
    {"--size", true,
     [](AppOptions& o, const std::string& v) {
       const size_t x = v.find('x');
       if (x != std::string::npos && parseNumber(v.substr(0, x), o.width) &&
           parseNumber(v.substr(x + 1), o.height) && o.width >= 160 && o.height >= 90 &&
           o.width <= 7680 && o.height <= 4320)
         return std::string();
       return "expected WxH between 160x90 and 7680x4320, got " + quote(v, '\'');
     }},
    {"--fps", true,
     [](AppOptions& o, const std::string& v) {
       return readNumber(v, o.fps, 1.0, 240.0, "frames per second in [1, 240]");
     }},
    {"--seconds", true,
     [](AppOptions& o, const std::string& v) {
       double seconds = 0;
       o.seconds = 0.0;
       // written so that zero is refused while 1e-300 is not
       if (parseNumber(v, seconds) && seconds > 0 && seconds <= 86400)
         return o.seconds = seconds, std::string();
       return "expected seconds in (0, 86400], got " + quote(v, '\'');
     }},
    {"--step-hz", true,
     [](AppOptions& o, const std::string& v) {
       return readNumber(v, o.step_hz.emplace(), 30.0, 2000.0, "a rate in [30, 2000] Hz");
     }},
    {"--seed", true,
     [](AppOptions& o, const std::string& v) {
       return readNumber(v, o.seed.emplace(), uint64_t(0), UINT64_MAX, "a non-negative integer");
     }},
    {"--bindings", true,
     [](AppOptions& o, const std::string& v) { return o.bindings_path = v, std::string(); }},
    {"--volume", true,
     [](AppOptions& o, const std::string& v) {
       return readNumber(v, o.volume, 0.0, 1.0, "a volume in [0, 1]");
     }},
    {"--autopilot", true,
     [](AppOptions& o, const std::string& v) {
       o.autopilot = v;
       if (v == "flipflop" || v == "none" || v.rfind("script:", 0) == 0) return std::string();
       return "expected flipflop, none or script:FILE, got " + quote(v, '\'');
     }},
    {"--screenshot", true,
     [](AppOptions& o, const std::string& v) { return o.screenshot_path = v, std::string(); }},
    {"--json", true,
     [](AppOptions& o, const std::string& v) { return o.json_path = v, std::string(); }},
    {"--junit", true,
     [](AppOptions& o, const std::string& v) { return o.junit_path = v, std::string(); }},
    {"--report", true,
     [](AppOptions& o, const std::string& v) { return o.report_dir = v, std::string(); }},
    {"--record", true,
     [](AppOptions& o, const std::string& v) { return o.record_path = v, std::string(); }},
    {"--replay", true,
     [](AppOptions& o, const std::string& v) { return o.replay_path = v, std::string(); }},
    {"--review", true,
     [](AppOptions& o, const std::string& v) {
       return o.review = true, o.replay_path = v, std::string();
     }},
    {"--frames", true,
     [](AppOptions& o, const std::string& v) { return o.frames_dir = v, std::string(); }},
    {"--scenario", true,
     [](AppOptions& o, const std::string& v) { return o.scenario_path = v, std::string(); }},
    {"--edit", true,
     [](AppOptions& o, const std::string& v) { return o.edit_path = v, std::string(); }},
    {"--from", true,
     [](AppOptions& o, const std::string& v) { return o.edit_from = v, std::string(); }},
    {"--trainee", true,
     [](AppOptions& o, const std::string& v) {
       o.trainee = v;
       return traineeNameProblem(v);
     }},
    {"--course", true,
     [](AppOptions& o, const std::string& v) { return o.course_path = v, std::string(); }},
    {"--exercise", true,
     [](AppOptions& o, const std::string& v) { return o.exercise = v, std::string(); }},
    {"--records", true,
     [](AppOptions& o, const std::string& v) { return o.records = v, std::string(); }},
    {"--station", true,
     [](AppOptions& o, const std::string& v) {
       Result<std::pair<std::string, int>> where = parseHostPort(v, "--station");
       o.station = v;
       return where ? std::string() : where.errors().front().message;
     }},
    {"--station-clients", true,
     [](AppOptions& o, const std::string& v) {
       return readNumber(v, o.station_clients, 1, 64, "a number of clients in [1, 64]");
     }},
    {"--audio-wav", true,
     [](AppOptions& o, const std::string& v) { return o.audio_wav_path = v, std::string(); }},
    {"--vehicle", true,
     [](AppOptions& o, const std::string& v) { return o.vehicle_path = v, std::string(); }},
};

// flags that cannot go together, and what each combination lacks
void checkCombinations(const AppOptions& options, std::vector<Error>& errors) {
  auto fail = [&](const char* flag, const char* message) {
    errors.push_back(Error{"", 0, 0, flag, message});
  };
  if (options.headless && options.no_render)
    fail("--no-render", "cannot be combined with --headless");
  if (options.screenshot_path && options.no_render)
    fail("--screenshot", "needs rendering (drop --no-render)");
  if (options.audio_wav_path && !options.headless && !options.no_render)
    fail("--audio-wav", "is for headless runs (add --headless or --no-render)");
  if (options.record_path && options.replay_path)
    fail("--replay", "cannot be combined with --record");
  if (options.course_path && options.trainee.empty())
    fail("--course", "needs --trainee: a course's progress is a trainee's");
  if (!options.exercise.empty() && !options.course_path)
    fail("--exercise", "names an exercise of a course: it needs --course");
  if (!options.trainee.empty() && (options.replay_path || options.review))
    fail("--trainee", "records new attempts: a replay or a review is not one");
  if (options.course_path && !options.scenario_path.empty())
    fail("--scenario", "cannot be combined with --course: the exercise names its scenario");
  if (options.frames_dir && !(options.review && options.headless))
    fail("--frames", "writes a review's frames: it needs --review FILE.rec --headless");
  if (options.review && options.no_render)
    fail("--review", "shows the run: it cannot be combined with --no-render");
  if (options.review && options.station)
    fail("--station", "serves live runs and replays (--replay); a review has its own window");
  if (options.edit_from && !options.edit_path)
    fail("--from", "names what a new scenario starts from: it needs --edit FILE.toml");
  if (options.edit_path) {
    const std::pair<bool, const char*> running[] = {{!options.scenario_path.empty(), "--scenario"},
                                                    {options.replay_path.has_value(), "--replay"},
                                                    {options.no_render, "--no-render"},
                                                    {!options.trainee.empty(), "--trainee"},
                                                    {options.station.has_value(), "--station"},
                                                    {options.course_path.has_value(), "--course"}};
    for (const auto& [given, flag] : running)
      if (given) fail(flag, "cannot be combined with --edit: the editor runs its own test drives");
  }
  // a replay runs what was recorded; a flag it would ignore is a mistake worth saying
  if (options.replay_path) {
    const std::pair<bool, const char*> ignored[] = {{!options.scenario_path.empty(), "--scenario"},
                                                    {options.seed.has_value(), "--seed"},
                                                    {options.step_hz.has_value(), "--step-hz"},
                                                    {options.seconds.has_value(), "--seconds"},
                                                    {!options.vehicle_path.empty(), "--vehicle"},
                                                    {!options.autopilot.empty(), "--autopilot"}};
    for (const auto& [given, flag] : ignored)
      if (given)
        fail(flag,
             "cannot be combined with --replay: a replay runs the recording's own scenario, "
             "vehicle, seed, rate, length and controls");
  }
}

}  // namespace

Result<AppOptions> parseAppOptions(const std::vector<std::string>& args) {
  AppOptions options;
  std::vector<Error> errors;
  auto fail = [&](const std::string& flag, const std::string& message) {
    errors.push_back(Error{"", 0, 0, flag, message});
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& name = args[i];
    if (name == "--check") {
      // every following argument up to the next flag is a file to check
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        options.check_paths.push_back(args[++i]);
      if (options.check_paths.empty()) fail(name, "needs at least one scenario file");
      continue;
    }
    const Flag* flag = nullptr;
    for (const Flag& f : kFlags)
      if (name == f.name) flag = &f;
    if (!flag) {
      fail(shortened(name), "unknown option (see --help)");
      continue;
    }
    if (flag->takes_value && i + 1 >= args.size()) {
      fail(name, "needs a value");
      continue;
    }
    const std::string value = flag->takes_value ? args[++i] : std::string();
    if (const std::string problem = flag->apply(options, value); !problem.empty())
      fail(name, problem);
  }
  checkCombinations(options, errors);
  if (!errors.empty()) return errors;
  return options;
}

}  // namespace rcvsim
