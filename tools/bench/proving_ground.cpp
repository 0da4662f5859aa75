// rcvsim-bench proving-ground: the vehicle's data sheet, measured on lanes after the NIST / ASTM
// E54.09 response-robot test methods (inclines, steps, gaps, a side slope) and on the flat
// (speed per gear, acceleration, braking, pivot, turning circles). Every figure comes from a
// committed driver (tools/experiments), so the same vehicle file gives the same sheet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench_util.h"
#include "benches.h"
#include "experiments.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim::bench {

namespace {

void usage() {
  std::printf(
      "usage: rcvsim-bench proving-ground [--vehicle FILE] [--json FILE]\n"
      "  --vehicle FILE  the vehicle file to measure (default assets/vehicles/mv3.toml)\n"
      "  --json FILE     the data sheet as JSON\n");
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
  // the lanes: each trial printed, the sweep stops at the first that fails
  const auto trial = [](const char* lane, double value, bool passed, const std::string& detail) {
    std::printf("    %-14s %6.2f  %-6s %s\n", lane, value, passed ? "pass" : "FAIL",
                detail.c_str());
    std::fflush(stdout);
    return passed;
  };
  char detail[160];
  const std::vector<double> slopes = range(10, 45, 5);
  add("incline_climbed_deg", "steepest incline climbed (mu 0.8)",
      largestPassing(slopes,
                     [&](double s) {
                       const InclineResult r = climbIncline(v, s, 0.8);
                       std::snprintf(detail, sizeof detail,
                                     "crest %s, %.1f m in %.1f s, pitch up to %.1f deg",
                                     r.reached_crest ? "reached" : "not reached", r.progress_m,
                                     r.seconds, r.top_pitch_deg);
                       return trial("incline", s, r.climbed, detail);
                     }),
      "deg");
  for (const auto& [handbrake, key, what] :
       {std::tuple{true, "incline_held_handbrake_deg", "steepest incline held, handbrake"},
        std::tuple{false, "incline_held_free_deg", "steepest incline held, no handbrake"}})
    add(key, what,
        largestPassing(
            slopes,
            [&](double s) {
              const SlopeHoldResult r = holdOnSlope(v, s, handbrake);
              std::snprintf(detail, sizeof detail, "slid %.3f m in %.0f s", r.slide_m, r.seconds);
              return trial(handbrake ? "hold, brake" : "hold, free", s, r.slide_m < 0.05, detail);
            }),
        "deg");
  add("step_m", "highest step climbed",
      largestPassing(range(0.10, 0.60, 0.05),
                     [&](double h) {
                       const CrossingResult r = climbStep(v, h);
                       std::snprintf(detail, sizeof detail, "%.1f m in %.1f s", r.progress_m,
                                     r.seconds);
                       return trial("step", h, r.crossed, detail);
                     }),
      "m");
  add("bars_m", "highest bars at the wheel pitch",
      largestPassing(range(0.04, 0.20, 0.02),
                     [&](double h) {
                       const CrossingResult r = crossBars(v, h, 0.04, v.road_wheel_pitch, 8);
                       std::snprintf(detail, sizeof detail, "%.1f m in %.1f s", r.progress_m,
                                     r.seconds);
                       return trial("bars", h, r.crossed, detail);
                     }),
      "m");
  add("gap_m", "widest gap crossed",
      largestPassing(range(0.2, 1.5, 0.1),
                     [&](double w) {
                       const GapResult r = crossGap(v, w);
                       std::snprintf(detail, sizeof detail, "%s in %.1f s",
                                     r.fell_in ? "fell in" : "kept up", r.seconds);
                       return trial("gap", w, r.crossed, detail);
                     }),
      "m");
  add("side_slope_deg", "steepest side slope stood on",
      largestPassing(range(10, 60, 5),
                     [&](double s) {
                       const SideSlopeResult r = standOnSideSlope(v, s);
                       std::snprintf(detail, sizeof detail, "roll up to %.1f deg, slid %.3f m",
                                     r.roll_deg, r.slide_m);
                       return trial("side slope", s, !r.tipped && r.slide_m < 0.1, detail);
                     }),
      "deg");
  return sheet;
}

}  // namespace

int runProvingGround(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (flags.has("help")) return usage(), 0;
  if (!flags.check({"vehicle", "json", "help"})) return usage(), 2;
  const std::string path =
      flags.text("vehicle", std::string(RCVSIM_SOURCE_DIR) + "/assets/vehicles/mv3.toml");
  Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(path);
  if (!vehicle) return std::fprintf(stderr, "%s", vehicle.describeErrors().c_str()), 2;
  std::printf("data sheet of %s, measured\n", path.c_str());
  const std::vector<Figure> sheet = measure(vehicle.value());
  // measured against claimed: each claim must hold within the file's tolerance
  const Capabilities& claims = vehicle->capabilities;
  int off = 0;
  if (!claims.claimed.empty())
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
    std::ofstream json(flags.text("json"));
    json << "{\n  \"vehicle\": \"" << path << "\",\n  \"figures\": {\n";
    for (size_t i = 0; i < sheet.size(); ++i)
      json << "    \"" << sheet[i].key << "\": " << sheet[i].value
           << (i + 1 < sheet.size() ? ",\n" : "\n");
    json << "  },\n  \"tolerance\": " << claims.tolerance << ",\n  \"claims\": {\n"
         << json_claims << (json_claims.empty() ? "" : "\n") << "  }\n}\n";
    if (!json) return std::fprintf(stderr, "cannot write %s\n", flags.text("json").c_str()), 1;
  }
  if (off) std::printf("%d figure(s) off the claimed data sheet\n", off);
  return off ? 1 : 0;
  return 0;
}

}  // namespace rcvsim::bench
