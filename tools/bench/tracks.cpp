// rcvsim-bench tracks: the paper's track-collision experiment (section VII-A, Fig. 3).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench_util.h"
#include "benches.h"
#include "experiments.h"

namespace rcvsim::bench {

namespace {

bool writeTrace(const std::filesystem::path& path, const WheelTrace& trace) {
  std::ostringstream out;
  out << "time_s,wheel_x_m,wheel_z_m,body_z_m\n";
  for (size_t i = 0; i < trace.time.size(); ++i)
    out << trace.time[i] << "," << trace.x[i] << "," << trace.z[i] << "," << trace.body_z[i]
        << "\n";
  return writeOutput(path.string(), out.str());
}

}  // namespace

int runTracksBench(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (!flags.check({"out", "json", "speed", "step", "vehicle"})) return 2;
  const double speed = flags.number("speed", 1.5), height = flags.number("step", 0.10);
  const std::string path =
      flags.text("vehicle", std::string(RCVSIM_SOURCE_DIR) + "/assets/vehicles/mv3.toml");
  const Result<TrackedVehicleSettings> loaded = loadVehicleSettings(path);
  if (!loaded) return std::fprintf(stderr, "%s", loaded.describeErrors().c_str()), 2;
  const TrackedVehicleSettings& vehicle = loaded.value();
  const WheelTrace sphere = traceSphereRigOverStep(vehicle, speed, height);
  const WheelTrace raycast = traceRaycastOverStep(vehicle, speed, height);
  // the jamming case: bars as tall as half a wheel radius, one per wheel gap, from a standstill
  TrackedVehicleSettings unguarded = vehicle;
  unguarded.guard.reset();
  const double bar_height = 0.10, bar_thickness = 0.04;
  const CrossingResult with_guard =
      crossBars(vehicle, bar_height, bar_thickness, vehicle.road_wheel_pitch, 8);
  const CrossingResult without_guard =
      crossBars(unguarded, bar_height, bar_thickness, vehicle.road_wheel_pitch, 8);
  auto verdict = [](const CrossingResult& r) { return r.crossed ? "crossed" : "stuck"; };

  const std::string out_dir = flags.text("out", "bench-out/tracks");
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (!writeTrace(std::filesystem::path(out_dir) / "sphere_trace.csv", sphere) ||
      !writeTrace(std::filesystem::path(out_dir) / "raycast_trace.csv", raycast)) {
    std::fprintf(stderr, "rcvsim-bench tracks: cannot write CSVs into %s\n", out_dir.c_str());
    return 1;
  }
  if (flags.has("json")) {
    std::ostringstream json;
    json << "{\n  \"speed_m_s\": " << speed << ",\n  \"step_m\": " << height << ",\n";
    for (auto [name, t] : {std::pair{"sphere", &sphere}, std::pair{"raycast", &raycast}})
      json << "  \"" << name << "\": {\"max_step_dz_mm\": " << t->max_step_dz_mm
           << ", \"peak_wheel_accel_m_s2\": " << t->peak_wheel_accel
           << ", \"peak_body_accel_m_s2\": " << t->peak_body_accel
           << ", \"chassis_jolt_m_s2\": " << t->body_jolt
           << ", \"chassis_jolt_25ms_m_s2\": " << t->body_jolt_25ms
           << ", \"camera_jolt_m_s2\": " << t->camera_jolt
           << ", \"camera_jolt_25ms_m_s2\": " << t->camera_jolt_25ms
           << ", \"crossed\": " << (t->crossed ? "true" : "false") << "},\n";
    json << "  \"jam\": {\"with_guard\": \"" << verdict(with_guard) << "\", \"without_guard\": \""
         << verdict(without_guard) << "\"}\n}\n";
    if (!writeOutput(flags.text("json"), json.str())) return 1;
  }
  std::printf("track-collision experiment: %.2f m/s over a %.0f mm step, CSVs in %s\n", speed,
              height * 1000, out_dir.c_str());
  std::printf("%-10s %16s %18s %18s %8s\n", "model", "max_step_dz_mm", "peak_wheel_m_s2",
              "peak_body_m_s2", "crossed");
  for (auto [name, t] : {std::pair{"sphere", &sphere}, std::pair{"raycast", &raycast}})
    std::printf("%-10s %16.2f %18.1f %18.1f %8s\n", name, t->max_step_dz_mm, t->peak_wheel_accel,
                t->peak_body_accel, t->crossed ? "yes" : "no");
  std::printf("peak acceleration (m/s^2), in one step and over 25 ms:\n");
  std::printf("%-10s %14s %14s %14s %14s\n", "model", "chassis", "chassis_25ms", "camera",
              "camera_25ms");
  for (auto [name, t] : {std::pair{"sphere", &sphere}, std::pair{"raycast", &raycast}})
    std::printf("%-10s %14.1f %14.1f %14.1f %14.1f\n", name, t->body_jolt, t->body_jolt_25ms,
                t->camera_jolt, t->camera_jolt_25ms);
  std::printf("sphere over raycast, chassis over 25 ms: %.1fx\n",
              sphere.body_jolt_25ms / std::max(raycast.body_jolt_25ms, 1e-9));
  std::printf(
      "jamming: %d bars %.0f mm tall at the %.2f m wheel pitch: with guard %s, without %s\n", 8,
      bar_height * 1000, vehicle.road_wheel_pitch, verdict(with_guard), verdict(without_guard));
  return 0;
}

}  // namespace rcvsim::bench
