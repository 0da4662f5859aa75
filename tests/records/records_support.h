// Test helper: attempts to store, each one's files and numbers telling it apart.
#pragma once

#include <string>

#include "rcvsim/records/records.h"

namespace rcvsim::test {

/// An attempt of `trainee` whose report and recording are `file_bytes` long and spell its id,
/// so that a file of another attempt, or a cut one, is seen.
inline AttemptRecord sampleAttempt(const std::string& trainee, int n, size_t file_bytes = 64) {
  AttemptRecord a;
  a.id = newUuid();
  a.trainee = trainee;
  a.course = "mv3_operator";
  a.exercise = n % 2 ? "hurdle" : "yard";
  a.scenario_file = a.exercise + ".toml";
  a.scenario_name = "Exercise " + a.exercise;
  a.scenario_hash = "0123456789abcdef";
  a.vehicle_hash = "fedcba9876543210";
  a.station = "station";
  a.started_at =
      "2026-12-24T10:00:" + std::string(n < 10 ? "0" : "") + std::to_string(n % 60) + "Z";
  a.ended_at = a.started_at;
  a.duration_s = 10.0 + n;
  a.result = n % 3 ? "success" : "failure";
  a.score = 50.0 + n;
  a.passed = a.result == "success";
  a.skills = {{"precision", 90.0 - n}, {"safety", 100.0}};
  a.criteria = {{"impacts", "safety", double(n % 4), 100.0 - 10 * (n % 4)},
                {"time_s", "time", 10.0 + n, 80.0}};
  a.report_json.reserve(file_bytes);
  while (a.report_json.size() < file_bytes) a.report_json += a.id;
  a.report_json.resize(file_bytes);
  a.recording = a.report_json;
  return a;
}

}  // namespace rcvsim::test
