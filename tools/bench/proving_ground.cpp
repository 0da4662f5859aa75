// rcvsim-bench proving-ground: the vehicle's data sheet, measured on lanes after the NIST / ASTM
// E54.09 response-robot test methods (inclines, steps, gaps, a side slope) and on the flat
// (speed per gear, acceleration, braking, pivot, turning circles). Every figure comes from a
// committed driver (tools/experiments), so the same vehicle file gives the same sheet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <filesystem>

#include "bench_util.h"
#include "benches.h"
#include "canvas.h"
#include "experiments.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim::bench {

namespace {

void usage() {
  std::printf(
      "usage: rcvsim-bench proving-ground [--vehicle FILE] [--json FILE] [--lanes DIR] [--out "
      "DIR]\n"
      "  --vehicle FILE  the vehicle file to measure (default assets/vehicles/mv3.toml)\n"
      "  --json FILE     the data sheet as JSON\n"
      "  --lanes DIR     also drive the test lanes there (scenarios/proving_ground) and score "
      "them\n"
      "  --out DIR       with --lanes: a PNG of each lane's traces there\n"
      "  --lanes-only    with --lanes: skip the data sheet's manoeuvres\n"
      "  --compare       with --lanes: drive them with the five-wheel variant, the hinged-wheel\n"
      "                  variant and the ray-cast reference too, and print them side by side\n");
}

// a vehicle the lanes are driven with
struct Entrant {
  std::string name;  ///< as the tables and the JSON name it
  TrackedVehicleSettings vehicle;
  LaneRig rig = LaneRig::SphereWheels;
};

// one lane driven and scored as the test methods score it
struct LaneScore {
  std::string lane, entrant;
  std::string not_driven;  ///< why the entrant could not drive it (empty: it did)
  int asked = 0;
  LaneRun run;
};

// how a lane's run ended
std::string ending(const LaneScore& s) {
  const LaneRun& r = s.run;
  if (!s.not_driven.empty()) return s.not_driven;
  return r.stalled                       ? "stalled"
         : r.repetitions >= s.asked      ? "done"
         : r.result == RunState::Running ? "time"
                                         : runStateName(r.result);
}

// "3 of 3", with how it ended when short of that
std::string outcome(const LaneScore& s) {
  const std::string done = std::to_string(s.run.repetitions) + " of " + std::to_string(s.asked);
  return s.run.repetitions >= s.asked ? done : done + ", " + ending(s);
}

// a panel of traces against a shared x: its frame, the range of each axis written at its ends
void plotPanel(Canvas& c, float x0, float y0, float w, float h, const std::string& title,
               const std::string& x_unit, const std::vector<double>& xs,
               const std::vector<std::pair<const std::vector<double>*, uint32_t>>& traces,
               const std::string& y_unit) {
  double lo_x = 1e300, hi_x = -1e300, lo = 1e300, hi = -1e300;
  for (double v : xs) lo_x = std::min(lo_x, v), hi_x = std::max(hi_x, v);
  for (const auto& [ys, colour] : traces)
    for (double v : *ys) lo = std::min(lo, v), hi = std::max(hi, v);
  if (xs.empty()) return;
  if (hi - lo < 1e-3) lo -= 0.5, hi += 0.5;
  if (hi_x - lo_x < 1e-3) hi_x = lo_x + 1;
  const uint32_t grey = 0xff808080, black = 0xff202020;
  c.line(x0, y0 + h, x0 + w, y0 + h, grey, 1);
  c.line(x0, y0, x0, y0 + h, grey, 1);
  if (lo < 0 && hi > 0) {
    const float zero = y0 + h - float((0 - lo) / (hi - lo)) * h;
    c.line(x0, zero, x0 + w, zero, grey, 1, 4);
  }
  c.text(title, x0, y0 - 22, black);
  char label[64];
  std::snprintf(label, sizeof label, "%.2f %s", hi, y_unit.c_str());
  c.text(label, x0 + 6, y0 + 4, grey, 1.5f);
  std::snprintf(label, sizeof label, "%.2f %s", lo, y_unit.c_str());
  c.text(label, x0 + 6, y0 + h - 16, grey, 1.5f);
  std::snprintf(label, sizeof label, "%.1f %s", lo_x, x_unit.c_str());
  c.text(label, x0, y0 + h + 6, grey, 1.5f);
  std::snprintf(label, sizeof label, "%.1f %s", hi_x, x_unit.c_str());
  c.text(label, x0 + w - 90, y0 + h + 6, grey, 1.5f);
  for (const auto& [ys, colour] : traces)
    for (size_t i = 1; i < xs.size() && i < ys->size(); ++i)
      c.line(x0 + float((xs[i - 1] - lo_x) / (hi_x - lo_x)) * w,
             y0 + h - float(((*ys)[i - 1] - lo) / (hi - lo)) * h,
             x0 + float((xs[i] - lo_x) / (hi_x - lo_x)) * w,
             y0 + h - float(((*ys)[i] - lo) / (hi - lo)) * h, colour, 2);
}

// the lane's traces: the path seen from above and from the side, the pitch and roll, the speed
Status plotLane(const LaneScore& s, const std::string& path) {
  Canvas c(1000, 860);
  const LaneRun& r = s.run;
  char title[160];
  std::snprintf(title, sizeof title, "%s (%s): %d of %d repetitions, %d faults%s", s.lane.c_str(),
                s.entrant.c_str(), r.repetitions, s.asked, r.faults, r.stalled ? ", stalled" : "");
  c.text(title, 30, 16, 0xff202020, 2.5f);
  const uint32_t blue = 0xffc06020, red = 0xff2020d0, green = 0xff20a020;
  plotPanel(c, 60, 90, 900, 150, "path from above: y against x", "m", r.x, {{&r.y, blue}}, "m");
  plotPanel(c, 60, 290, 900, 150, "chassis height against x", "m", r.x, {{&r.z, blue}}, "m");
  plotPanel(c, 60, 490, 900, 130, "pitch (blue) and roll (red) against time", "s", r.time,
            {{&r.pitch_deg, blue}, {&r.roll_deg, red}}, "deg");
  plotPanel(c, 60, 670, 900, 130, "forward speed against time", "s", r.time, {{&r.speed, green}},
            "m/s");
  return writePng(path, c.image);
}

// every lane file in `dir` with a repeat_lane, driven by each entrant in the low gear (the
// sustained-speed loop in the normal one) for at most 3 repetitions
std::vector<LaneScore> driveLanes(const std::string& dir, const std::vector<Entrant>& entrants,
                                  const std::string& out) {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error))
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  if (error) {
    std::fprintf(stderr, "cannot read the lanes in %s: %s\n", dir.c_str(), error.message().c_str());
    return {};
  }
  std::sort(files.begin(), files.end());
  std::vector<LaneScore> scores;
  std::printf("\nthe test lanes in %s (a committed waypoint driver, 3 repetitions at most):\n",
              dir.c_str());
  std::printf("  %-20s %-10s %12s %7s %12s %9s  %s\n", "lane", "vehicle", "repetitions", "faults",
              "mean_rep_s", "driven_s", "end");
  for (const std::string& file : files) {
    Result<Scenario> scenario = loadScenario(file, std::string(RCVSIM_SOURCE_DIR) + "/assets");
    if (!scenario) {
      std::fprintf(stderr, "%s", scenario.describeErrors().c_str());
      continue;
    }
    SimulationDef def = scenario->sim;
    // a lane of repetitions, or the sled tow: tied and pulled once, by the rig's rope
    const auto lane = std::find_if(def.objectives.begin(), def.objectives.end(),
                                   [](auto& o) { return o.kind == ObjectiveKind::RepeatLane; });
    const bool tow = std::any_of(def.objectives.begin(), def.objectives.end(),
                                 [](auto& o) { return o.kind == ObjectiveKind::TowIntoZone; });
    if (lane == def.objectives.end() && !tow) continue;
    for (const Entrant& entrant : entrants) {
      def.vehicle = entrant.vehicle;
      LaneScore score;
      score.lane = std::filesystem::path(file).stem().string();
      score.entrant = entrant.name;
      score.asked = lane != def.objectives.end() ? std::min(3, lane->repetitions) : 1;
      if (lane != def.objectives.end())
        score.run = driveLane(def, score.asked, 400, entrant.rig);
      else if (entrant.rig == LaneRig::SphereWheels)
        score.run = driveTowLane(def, 400);
      else
        score.not_driven = "no tow rope";
      const LaneRun& r = score.run;
      std::printf("  %-20s %-10s %8d of %d %7d %12.1f %9.1f  %s\n", score.lane.c_str(),
                  entrant.name.c_str(), r.repetitions, score.asked, r.faults, r.mean_repetition_s,
                  r.seconds, ending(score).c_str());
      std::fflush(stdout);
      if (!out.empty()) {
        const std::string suffix = &entrant == &entrants.front() ? "" : "_" + entrant.name;
        const Status plotted = plotLane(score, out + "/lane_" + score.lane + suffix + ".png");
        if (!plotted) std::fprintf(stderr, "%s", plotted.describeErrors().c_str());
      }
      scores.push_back(std::move(score));
    }
  }
  if (entrants.size() < 2) return scores;
  // side by side: a row per lane, a column per entrant
  std::printf("\nclean repetitions per lane, side by side:\n  %-20s", "lane");
  for (const Entrant& entrant : entrants) std::printf(" %-20s", entrant.name.c_str());
  for (size_t i = 0; i < scores.size(); ++i) {
    if (i % entrants.size() == 0) std::printf("\n  %-20s", scores[i].lane.c_str());
    std::printf(" %-20s", outcome(scores[i]).c_str());
  }
  std::printf("\n");
  return scores;
}

// one line of the sheet: what, the measured value, its unit
struct Figure {
  std::string key;
  std::string what;
  double value = 0;
  std::string unit;
};

// the largest value of `sweep` for which `passes` holds, going up until the first that fails;
// below the first: 0
template <typename Passes>
double largestPassing(const std::vector<double>& sweep, Passes passes) {
  double best = 0;
  for (double v : sweep) {
    if (!passes(v)) break;
    best = v;
  }
  return best;
}

// one trial of a sweep: whether it passed, and what it measured, for people
struct Trial {
  bool passed = false;
  std::string detail;
};

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

std::vector<double> range(double from, double to, double step) {
  std::vector<double> out;
  for (double v = from; v <= to + 1e-9; v += step) out.push_back(v);
  return out;
}

std::vector<Figure> measure(const TrackedVehicleSettings& v) {
  std::vector<Figure> sheet;
  const auto add = [&](const char* key, const char* what, double value, const char* unit) {
    sheet.push_back({key, what, value, unit});
    std::printf("  %-34s %9.2f %s\n", what, value, unit);
    std::fflush(stdout);
  };
  const SpeedResult low = accelerateAndStop(v, Gear::Low);
  const SpeedResult normal = accelerateAndStop(v, Gear::Normal);
  add("top_speed_low_mps", "top speed, low gear", low.top_speed, "m/s");
  add("top_speed_normal_mps", "top speed, normal gear", normal.top_speed, "m/s");
  add("time_to_90_normal_s", "0 to 90 % of top speed, normal", normal.time_to_90_s, "s");
  add("braking_normal_m", "stop from top speed (throttle off)", normal.braking_m, "m");
  const PivotResult pivot = pivotInPlace(v, 90);
  add("pivot_rate_deg_s", "pivot rate, full steering", pivot.peak_rate_deg_s, "deg/s");
  for (const auto& [steering, key, what] :
       {std::tuple{0.25, "turn_radius_25_m", "turning radius, steering 0.25"},
        std::tuple{0.5, "turn_radius_50_m", "turning radius, steering 0.5"},
        std::tuple{1.0, "turn_radius_100_m", "turning radius, full steering"}})
    add(key, what, steadyTurn(v, steering).radius_m, "m");
  // the lanes: a sweep up each apparatus, every trial printed, stopping at the first that fails
  const auto sweep = [&](const char* key, const char* what, const char* unit, const char* lane,
                         const std::vector<double>& values,
                         const std::function<Trial(double)>& run) {
    add(key, what,
        largestPassing(values,
                       [&](double value) {
                         const Trial t = run(value);
                         std::printf("    %-14s %6.2f  %-6s %s\n", lane, value,
                                     t.passed ? "pass" : "FAIL", t.detail.c_str());
                         std::fflush(stdout);
                         return t.passed;
                       }),
        unit);
  };
  const std::vector<double> slopes = range(10, 45, 5);
  sweep("incline_climbed_deg", "steepest incline climbed (mu 0.8)", "deg", "incline", slopes,
        [&](double slope) {
          const InclineResult r = climbIncline(v, slope, 0.8);
          return Trial{r.climbed, format("crest %s, %.1f m in %.1f s, pitch up to %.1f deg",
                                         r.reached_crest ? "reached" : "not reached", r.progress_m,
                                         r.seconds, r.top_pitch_deg)};
        });
  for (const auto& [handbrake, key, what] :
       {std::tuple{true, "incline_held_handbrake_deg", "steepest incline held, handbrake"},
        std::tuple{false, "incline_held_free_deg", "steepest incline held, no handbrake"}})
    sweep(key, what, "deg", handbrake ? "hold, brake" : "hold, free", slopes, [&](double slope) {
      const SlopeHoldResult r = holdOnSlope(v, slope, handbrake);
      return Trial{r.slide_m < 0.05, format("slid %.3f m in %.0f s", r.slide_m, r.seconds)};
    });
  sweep("step_m", "highest step climbed", "m", "step", range(0.10, 0.60, 0.02), [&](double h) {
    const CrossingResult r = climbStep(v, h);
    return Trial{r.crossed, format("%.1f m in %.1f s", r.progress_m, r.seconds)};
  });
  sweep("bars_m", "highest bars at the wheel pitch", "m", "bars", range(0.04, 0.20, 0.02),
        [&](double h) {
          const CrossingResult r = crossBars(v, h, 0.04, v.road_wheel_pitch, 8);
          return Trial{r.crossed, format("%.1f m in %.1f s", r.progress_m, r.seconds)};
        });
  sweep("gap_m", "widest gap crossed", "m", "gap", range(0.2, 1.5, 0.1), [&](double w) {
    const GapResult r = crossGap(v, w);
    return Trial{r.crossed, format("%s in %.1f s", r.fell_in ? "fell in" : "kept up", r.seconds)};
  });
  // the speed falls with the slope and the load: the engine's torque falls as it turns faster
  for (const auto& [slope, key, what] :
       {std::tuple{10.0, "speed_slope_10_mps", "speed up a 10 deg slope, normal gear"},
        std::tuple{20.0, "speed_slope_20_mps", "speed up a 20 deg slope, normal gear"},
        std::tuple{30.0, "speed_slope_30_mps", "speed up a 30 deg slope, normal gear"}}) {
    // a ramp 10 m long, on which the whole vehicle stands at the speed's reading
    const double rise = 10 * std::tan(slope * M_PI / 180);
    add(key, what, climbIncline(v, slope, 0.8, Gear::Normal, rise).ramp_speed_mps, "m/s");
  }
  add("sled_pull_1500_n", "rope pull on a 1500 kg sled, low gear", towSled(v, 1500).pull_n, "N");
  std::map<double, double> sled_speed;
  sweep("sled_heaviest_kg", "heaviest sled kept moving, low gear", "kg", "sled",
        range(1000, 12000, 1000), [&](double kg) {
          const SledResult r = towSled(v, kg);
          sled_speed[kg] = r.speed_mps;
          return Trial{r.pulled, format("moved %.1f m, pull %.0f N, %.2f m/s", r.moved_m, r.pull_n,
                                        r.speed_mps)};
        });
  add("sled_speed_1000_mps", "speed towing a 1000 kg sled, low gear", sled_speed[1000], "m/s");
  add("sled_speed_5000_mps", "speed towing a 5000 kg sled, low gear", sled_speed[5000], "m/s");
  sweep("side_slope_deg", "steepest side slope stood on", "deg", "side slope", range(10, 60, 5),
        [&](double slope) {
          const SideSlopeResult r = standOnSideSlope(v, slope);
          return Trial{!r.tipped && r.slide_m < 0.1,
                       format("roll up to %.1f deg, slid %.3f m", r.roll_deg, r.slide_m)};
        });
  return sheet;
}

}  // namespace

int runProvingGround(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (flags.has("help")) return usage(), 0;
  if (!flags.check({"vehicle", "json", "help", "lanes", "out", "lanes-only", "compare"}))
    return usage(), 2;
  if (flags.has("out") && !flags.has("lanes"))
    return std::fprintf(stderr, "--out draws the lanes' traces: give --lanes DIR too\n"), 2;
  const std::string path =
      flags.text("vehicle", std::string(RCVSIM_SOURCE_DIR) + "/assets/vehicles/mv3.toml");
  Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(path);
  if (!vehicle) return std::fprintf(stderr, "%s", vehicle.describeErrors().c_str()), 2;
  std::printf("data sheet of %s, measured\n", path.c_str());
  for (const char* needs_lanes : {"lanes-only", "compare"})
    if (flags.has(needs_lanes) && !flags.has("lanes"))
      return std::fprintf(stderr, "--%s needs --lanes DIR\n", needs_lanes), 2;
  const std::vector<Figure> sheet =
      flags.has("lanes-only") ? std::vector<Figure>{} : measure(vehicle.value());
  std::vector<LaneScore> lanes;
  if (flags.has("lanes")) {
    const std::string out = flags.text("out");
    std::error_code made;
    if (!out.empty()) std::filesystem::create_directories(out, made);
    if (made)
      return std::fprintf(stderr, "cannot make %s: %s\n", out.c_str(), made.message().c_str()), 2;
    const std::string dir = flags.text("lanes");
    if (!std::filesystem::is_directory(dir))
      return std::fprintf(stderr, "--lanes %s: no such folder\n", dir.c_str()), 2;
    std::vector<Entrant> entrants = {{"rig", vehicle.value(), LaneRig::SphereWheels}};
    if (flags.has("compare")) {
      entrants.push_back({"five_wheel", fiveWheelVariant(vehicle.value()), LaneRig::SphereWheels});
      entrants.push_back({"hinged", hingedVariant(vehicle.value()), LaneRig::SphereWheels});
      entrants.push_back({"raycast", vehicle.value(), LaneRig::Raycast});
    }
    lanes = driveLanes(dir, entrants, out);
  }
  // measured against claimed: each claim must hold within the file's tolerance
  const Capabilities& claims = vehicle->capabilities;
  int off = 0;
  if (!claims.claimed.empty() && !sheet.empty())
    std::printf("\nagainst [capabilities] (tolerance %.0f %%):\n", 100 * claims.tolerance);
  std::string json_claims;
  for (const ClaimedFigure& claim : claims.claimed) {
    const auto measured = std::find_if(sheet.begin(), sheet.end(),
                                       [&](const Figure& f) { return f.key == claim.key; });
    if (measured == sheet.end()) continue;
    const double difference =
        (measured->value - claim.value) / std::max(std::abs(claim.value), 1e-9);
    const bool holds = std::abs(difference) <= claims.tolerance;
    off += !holds;
    std::printf("  %-34s %9.2f claimed %9.2f  %+6.1f %%  %s\n", measured->what.c_str(),
                measured->value, claim.value, 100 * difference, holds ? "ok" : "OFF");
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s    \"%s\": {\"measured\": %.6g, \"claimed\": %.6g, \"holds\": %s}",
                  json_claims.empty() ? "" : ",\n", claim.key.c_str(), measured->value, claim.value,
                  holds ? "true" : "false");
    json_claims += line;
  }
  if (flags.has("json")) {
    std::ostringstream json;
    json << "{\n  \"vehicle\": \"" << path << "\",\n  \"figures\": {\n";
    for (size_t i = 0; i < sheet.size(); ++i)
      json << "    \"" << sheet[i].key << "\": " << sheet[i].value
           << (i + 1 < sheet.size() ? ",\n" : "\n");
    json << "  },\n  \"tolerance\": " << claims.tolerance << ",\n  \"claims\": {\n"
         << json_claims << (json_claims.empty() ? "" : "\n") << "  },\n  \"lanes\": {";
    for (size_t i = 0; i < lanes.size(); ++i) {
      const LaneRun& r = lanes[i].run;
      const std::string key =
          lanes[i].entrant == "rig" ? lanes[i].lane : lanes[i].lane + "/" + lanes[i].entrant;
      json << (i ? ",\n" : "\n") << "    \"" << key << "\": {\"repetitions\": " << r.repetitions
           << ", \"asked\": " << lanes[i].asked << ", \"faults\": " << r.faults
           << ", \"mean_repetition_s\": " << r.mean_repetition_s
           << ", \"stalled\": " << (r.stalled ? "true" : "false");
      if (!lanes[i].not_driven.empty())
        json << ", \"not_driven\": \"" << lanes[i].not_driven << "\"";
      json << "}";
    }
    json << (lanes.empty() ? "" : "\n  ") << "}\n}\n";
    if (!writeOutput(flags.text("json"), json.str())) return 1;
  }
  if (off) std::printf("%d figure(s) off the claimed data sheet\n", off);
  return off ? 1 : 0;
}

}  // namespace rcvsim::bench
