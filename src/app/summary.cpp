#include "summary.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "rcvsim/core/files.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "report.h"
#include "run_report.h"

namespace rcvsim {

namespace {

// peak resident memory from the kernel's own bookkeeping (kB in /proc/self/status)
double peakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, size_t(fraction * double(values.size())))];
}

const char* resultText(RunState state) {
  return state == RunState::Running ? "running (time up before the objectives were settled)"
                                    : runStateName(state);
}

}  // namespace

void printSummary(const Session& session, const AppOptions& options) {
  const Simulation& sim = session.simulation();
  const RunTimings& t = session.timings();
  const Pose pose = sim.vehicle().chassisPose();
  std::printf("rcvsim: %.2f s simulated in %llu steps of 1/%g s (%.2f s wall, %.1fx real time)\n",
              sim.time(), static_cast<unsigned long long>(sim.stepCount()), sim.def().step_hz,
              t.wall_s, t.wall_s > 0 ? sim.time() / t.wall_s : 0.0);
  std::printf("distance_m   %.3f\n", sim.distanceTravelled());
  std::printf("final_pose   x %.3f  y %.3f  z %.3f  yaw %.1f deg\n", pose.position.x(),
              pose.position.y(), pose.position.z(), pose.yaw() * 180 / M_PI);
  std::printf("resets       %d\n", sim.stabilityResets());
  std::printf("state_hash   %s\n", hashToHex(sim.stateHash()).c_str());
  if (!t.frame_ms.empty())
    std::printf(
        "frames       %zu at %dx%d: median %.2f ms, p90 %.2f ms; first frame %.2f s "
        "after start\n",
        t.frame_ms.size(), options.width, options.height, percentile(t.frame_ms, 0.5),
        percentile(t.frame_ms, 0.9), t.first_frame_s);
  std::printf("peak_rss_mb  %.0f\n", peakRssMb());
  std::printf("result       %s\n", resultText(session.result()));
  if (const CriterionDef* abort = session.abortedBy())
    std::printf("  ended by the criterion %s reaching %g\n", metricName(abort->metric),
                *abort->abort_at);
  for (const ObjectiveSnapshot& o : sim.objectives())
    std::printf("  [%s] %s\n",
                o.done()     ? "done"
                : o.failed() ? "FAILED"
                             : "    ",
                o.description.c_str());
}

Status writeOutputs(Session& session, const AppOptions& options, const AppPaths& paths) {
  if (WavRecorder* wav = session.wav()) {
    if (Status s = wav->finish(); !s) return s;
    std::printf("audio        %s\n", options.audio_wav_path->c_str());
  }
  if (options.screenshot_path) {
    if (Status s = writePng(*options.screenshot_path, session.renderer()->readFramebuffer()); !s)
      return s;
    std::printf("screenshot   %s\n", options.screenshot_path->c_str());
  }
  if (options.json_path || options.junit_path) {
    const RunReport report = makeRunReport(session);
    if (options.json_path)
      if (Status s = writeFileAtomically(*options.json_path, runReportJson(report)); !s) return s;
    if (options.junit_path)
      if (Status s = writeFileAtomically(*options.junit_path, runReportJUnit(report)); !s) return s;
  }
  // a trainee's window run always leaves a report for the instructor
  const bool window = !options.headless && !options.no_render && !session.replay();
  if (options.report_dir || window) {
    const std::string dir = options.report_dir.value_or(defaultReportFolder(session));
    if (Status s = writeReportFolder(dir, session, paths); !s) return s;
    std::printf("report       %s/report.html\n", dir.c_str());
  }
  if (options.record_path) {
    const Recording recording = session.recording();
    if (Status s = writeRecording(*options.record_path, recording); !s) return s;
    std::printf("recorded     %llu frames to %s\n", (unsigned long long)recording.frame_count,
                options.record_path->c_str());
  }
  return Ok{};
}

bool replayMatches(const Session& session) {
  if (!session.replay()) return true;
  const uint64_t hash = session.simulation().stateHash();
  if (hash != session.replay()->final_hash) {
    std::fprintf(stderr, "rcvsim: replay diverged: state hash %s, recording says %s\n",
                 hashToHex(hash).c_str(), hashToHex(session.replay()->final_hash).c_str());
    return false;
  }
  std::printf("replay       matches the recorded state hash\n");
  return true;
}

}  // namespace rcvsim
