// rcvsim-bench rig: the measurements behind the rig's choices (drive mode, lateral friction,
// solver iterations), each variant through the same manoeuvres the acceptance tests use.
#include <chrono>
#include <cstdio>

#include "bench_util.h"
#include "benches.h"
#include "experiments.h"

namespace rcvsim::bench {

int runRigBench(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (!flags.check({"variant"})) return 2;
  struct Variant {
    const char* name;
    TrackedVehicleSettings settings;
  };
  std::vector<Variant> variants;
  const TrackedVehicleSettings base;
  variants.push_back({"default (belts, lateral 0.45, 5 it)", base});
  auto add = [&](const char* name, auto change) {
    TrackedVehicleSettings s = base;
    change(s);
    variants.push_back({name, s});
  };
  add("hinged wheels (the paper's)", [](auto& s) { s.drive_mode = DriveMode::HingeMotor; });
  add("isotropic friction", [](auto& s) { s.lateral_friction_scale = 1.0; });
  add("lateral 0.3", [](auto& s) { s.lateral_friction_scale = 0.3; });
  add("lateral 0.6", [](auto& s) { s.lateral_friction_scale = 0.6; });
  add("solver 10 it", [](auto& s) { s.solver_iterations = 10; });
  add("5 road wheels", [](auto& s) { s = fiveWheelVariant(s); });
  add("solver 20 it", [](auto& s) { s.solver_iterations = 20; });
  const std::string only = flags.text("variant");

  std::printf("%-38s %8s %8s %9s %9s %8s %8s %8s %8s %8s %9s\n", "variant", "drift_m", "v_max",
              "pivot_s", "pivot_dps", "shift_m", "turn_dps", "step20_s", "bars_s", "noguard",
              "step_us");
  for (const Variant& v : variants) {
    if (!only.empty() && only != v.name) continue;
    const StraightResult straight = driveStraight(v.settings, 10);
    const PivotResult pivot = pivotInPlace(v.settings, 90);
    const TurnResult turn = steadyTurn(v.settings, 0.5);
    const CrossingResult step = climbStep(v.settings, 0.20);
    const CrossingResult bars = crossBars(v.settings, 0.10, 0.04, v.settings.road_wheel_pitch, 8);
    TrackedVehicleSettings unguarded = v.settings;
    unguarded.guard.reset();
    const CrossingResult jam = crossBars(unguarded, 0.10, 0.04, v.settings.road_wheel_pitch, 8);
    // crossing times print as "-" when the rig did not get across
    auto seconds = [](const CrossingResult& r) {
      return r.crossed ? std::to_string(r.seconds).substr(0, 5) : std::string("-");
    };
    const auto start = std::chrono::steady_clock::now();
    const StraightResult timed = driveStraight(v.settings, 1000, 5);
    const double step_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count() /
        (timed.seconds * 240);
    std::printf("%-38s %8.3f %8.2f %9.2f %9.1f %8.3f %8.1f %8s %8s %8s %9.1f\n", v.name,
                straight.drift_m, straight.top_speed, pivot.seconds, pivot.peak_rate_deg_s,
                pivot.centre_shift_m, turn.yaw_rate_deg_s, seconds(step).c_str(),
                seconds(bars).c_str(), jam.crossed ? "crossed" : "stuck", step_us);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace rcvsim::bench
