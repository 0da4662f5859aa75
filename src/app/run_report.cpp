#include "run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "attempt.h"
#include "json_values.h"
#include "options.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "screens.h"

namespace rcvsim {

namespace {

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, size_t(fraction * double(values.size())))];
}

bool settled(const ObjectiveOutcome& o) {
  return o.state == ObjectiveState::Done || o.state == ObjectiveState::Failed;
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// ---- JSON ----

Json objectivesJson(const RunReport& report) {
  Json out = Json::array();
  for (const ObjectiveOutcome& o : report.objectives)
    out.push_back({{"description", o.description},
                   {"kind", o.limit ? "limit" : "goal"},
                   {"optional", o.optional},
                   {"state", objectiveStateName(o.state)},
                   {"settled_s", settled(o) ? finiteJson(o.settled_s) : Json(nullptr)}});
  return out;
}

Json frameJson(const std::vector<double>& frame_ms) {
  if (frame_ms.empty()) return {{"count", 0}, {"p50", nullptr}, {"p90", nullptr}, {"max", nullptr}};
  return {{"count", frame_ms.size()},
          {"p50", finiteJson(percentile(frame_ms, 0.5))},
          {"p90", finiteJson(percentile(frame_ms, 0.9))},
          {"max", finiteJson(*std::max_element(frame_ms.begin(), frame_ms.end()))}};
}

Json positionJson(const Vec3& p) {
  return Json::array({finiteJson(p.x()), finiteJson(p.y()), finiteJson(p.z())});
}

// the fields of an event's payload, named as the JSON reader wants them
void addEventFields(Json& out, const EventRecord& record) {
  const Event& e = record.event;
  if (e.prop().valid()) out["prop"] = e.prop().index, out["prop_name"] = record.prop_name;
  const auto objective = [&](ObjectiveId id) { out["objective"] = id.index; };
  const auto position = [&] { out["position"] = positionJson(e.position); };
  std::visit(
      Overloaded{
          [&](const ImpactData& d) {
            out["part"] = vehiclePartName(d.part), out["hit"] = bodyRoleName(d.hit);
            if (d.obstacle.valid()) out["obstacle"] = d.obstacle.index;
            if (d.plant.valid()) out["plant"] = d.plant.index;
            out["impulse_ns"] = finiteJson(d.impulse), position();
          },
          [&](const BreakData& d) {
            out["material"] = materialName(d.material), out["part"] = vehiclePartName(d.part);
            out["energy_j"] = finiteJson(d.energy), position();
          },
          [&](const BodyRemovedData& d) { out["hit"] = bodyRoleName(d.role); },
          [&](const PropHoldData& d) { out["hold"] = holdName(d.hold); },
          [&](const ActionRefusedData& d) {
            out["hold"] = holdName(d.hold);
            out["refusal"] = d.refusal == Refusal::NothingInReach    ? "nothing_in_reach"
                             : d.refusal == Refusal::NoRoomToSetDown ? "no_room_to_set_down"
                                                                     : "none";
          },
          [&](const GearChangedData& d) { out["gear"] = d.gear == Gear::Low ? "low" : "normal"; },
          [&](const HandbrakeChangedData& d) { out["engaged"] = d.engaged; },
          [&](const StabilityResetData& d) {
            out["safe_time_s"] = finiteJson(d.safe_time), position();
          },
          [&](const VehicleResetData&) { position(); },
          [&](const RunFinishedData& d) { out["result"] = runStateName(d.result); },
          [&](const LinkMarginData& d) { out["margin_db"] = finiteJson(d.margin_db); },
          [&](const LinkFaultStartedData& d) {
            out["fault"] = linkFaultKindName(d.fault.kind);
            out["duration_s"] = finiteJson(d.fault.duration_s);
          },
          [&](const VehicleFaultStartedData& d) {
            out["fault"] = vehicleFaultKindName(d.fault.kind);
            out["duration_s"] = finiteJson(d.fault.duration_s);
            if (d.fault.kind == VehicleFaultKind::TrackDrive)
              out["side"] = d.fault.side == 0 ? "left" : "right";
            else
              out["fraction"] = finiteJson(d.fault.fraction);
          },
          [&](const WeatherChangedData& d) {
            out["fog_density"] = finiteJson(d.weather.fog_density);
            out["time_of_day_h"] = finiteJson(d.weather.time_of_day_h);
          },
          [&](const InstructorOrderData& d) { out["order"] = instructorOrderName(d.order); },
          [&](const InstructorWordsData& d) { out["words"] = d.text; },
          [&](const ObjectiveDoneData& d) { objective(d.objective); },
          [&](const ObjectiveFailedData& d) { objective(d.objective); },
          [](const auto&) {},
      },
      e.data);
}

Json eventsJson(const RunReport& report) {
  Json out = Json::array();
  for (const EventRecord& record : report.events) {
    Json e = {{"time_s", finiteJson(record.event.time)},
              {"kind", eventKindName(record.event.kind())},
              {"source", eventSourceName(record.event.source)},
              {"text", record.text}};
    addEventFields(e, record);
    out.push_back(std::move(e));
  }
  return out;
}

// ---- JUnit ----

// XML 1.0 allows no control characters but tab, newline and return; an attribute's own
// newlines would be folded to spaces by the reader, so they are written as references
std::string xmlEscaped(const std::string& text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += attribute ? "&#10;" : "\n";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += attribute ? "&#9;" : "\t";
        break;
      default:
        out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
    }
  }
  return out;
}

/// One test case of the report and how it went.
struct TestCase {
  enum class Verdict { Passed, Failed, Error, Skipped };
  TestCase(std::string name, double time) : name(std::move(name)), time(time) {}
  std::string name;
  double time = 0.0;
  Verdict verdict = Verdict::Passed;
  std::string type;     ///< failure or error type
  std::string message;  ///< one line: what went wrong
  std::string text;     ///< the details
};

// what an objective's failure says beyond its time: where the vehicle was, and what it hit or
// broke in the half second before (the objective event itself names neither)
std::string failureContext(const RunReport& report, uint32_t objective, double time) {
  std::string out;
  std::vector<const EventRecord*> near;
  for (const EventRecord& r : report.events) {
    const auto* failed = r.event.get<ObjectiveFailedData>();
    if (failed && failed->objective.index == objective)
      out += formatted(" with the vehicle at x %.2f", r.event.position.x()) +
             formatted(", y %.2f", r.event.position.y());
    const bool cause = eventKindInfo(r.event.kind()).role == EventRole::Happening;
    if (cause && r.event.time <= time + 1e-9 && r.event.time >= time - 0.5) near.push_back(&r);
  }
  for (size_t i = near.size() > 3 ? near.size() - 3 : 0; i < near.size(); ++i)
    out += formatted("\n[t=%.3f] ", near[i]->event.time) + eventKindName(near[i]->event.kind()) +
           ": " + near[i]->text;
  return out;
}

// why an objective still open at the end is not met: a goal that counts failed with the run,
// whatever ended it; a limit or an optional goal is not to blame (they are skipped)
void judgeOpen(const RunReport& report, const ObjectiveOutcome& o, TestCase& c) {
  const std::string at = formatted("%.2f s", report.seconds);
  c.verdict = TestCase::Verdict::Skipped;
  if (o.limit) {
    c.message = "not broken in the " + at +
                " the run lasted; a limit is met only when the run "
                "succeeds";
    return;
  }
  if (o.optional) {
    c.message = "optional, not met in the " + at + " the run lasted";
    return;
  }
  c.verdict = TestCase::Verdict::Failed;
  c.type = report.state == RunState::TimeOut ? "time_out" : "not_met";
  if (report.state == RunState::TimeOut) {
    c.message = "not met before the time-out";
    c.text = o.description + "\nnot met when the time limit" +
             formatted(" of %g s", report.time_limit_s) + " passed at t=" + at;
  } else if (report.state == RunState::Running) {
    c.message = "not met: the run was " + report.result + " at t=" + at;
    c.text = o.description + "\nnot met when the run was " + report.result + " at t=" + at;
  } else {
    c.message = "not met: the run ended (" + report.result + ") at t=" + at + " first";
    c.text = o.description + "\n" + c.message +
             (report.aborted_by.empty() ? "" : "; " + report.aborted_by);
  }
}

TestCase objectiveCase(const RunReport& report, uint32_t index) {
  const ObjectiveOutcome& o = report.objectives[index];
  TestCase c(o.description, settled(o) ? o.settled_s : report.seconds);
  if (o.state == ObjectiveState::Done) return c;
  if (o.state != ObjectiveState::Failed) {
    judgeOpen(report, o, c);
    return c;
  }
  const std::string when = formatted("t=%.3f s", o.settled_s);
  // an optional objective does not decide the result: failing it leaves the run green
  c.verdict = o.optional ? TestCase::Verdict::Skipped : TestCase::Verdict::Failed;
  c.type = "objective_failed";
  c.message = (o.optional ? "optional, failed at " : "failed at ") + when;
  c.text = o.description + "\nfailed at " + when + failureContext(report, index, o.settled_s);
  return c;
}

std::vector<TestCase> junitCases(const RunReport& report) {
  std::vector<TestCase> cases;
  for (uint32_t i = 0; i < report.objectives.size(); ++i) cases.push_back(objectiveCase(report, i));
  // a run that could not go on is an error, not a failure of what it asked
  if (report.state == RunState::Aborted) {
    TestCase c("vehicle kept stable", report.seconds);
    c.verdict = TestCase::Verdict::Error, c.type = "aborted";
    c.message =
        formatted("run aborted at t=%.2f s: the vehicle could not be kept stable", report.seconds);
    c.text = c.message + " (" + std::to_string(report.tally.guard_resets) + " stability resets)";
    cases.push_back(c);
  }
  if (!report.aborted_by.empty()) {
    TestCase c("criteria within their abort values", report.seconds);
    c.verdict = TestCase::Verdict::Error, c.type = "criterion_abort";
    c.message = formatted("run ended at t=%.2f s: ", report.seconds) + report.aborted_by;
    c.text = c.message;
    cases.push_back(c);
  }
  if (report.replay) {
    TestCase c("replay matches its recording", report.seconds);
    if (report.state_hash != report.recorded_hash) {
      c.verdict = TestCase::Verdict::Failed, c.type = "replay_diverged";
      c.message = "replay diverged: state hash " + hashToHex(report.state_hash) +
                  ", recording says " + hashToHex(report.recorded_hash);
      c.text = c.message;
    }
    cases.push_back(c);
  }
  return cases;
}

// a JUnit time is a non-negative decimal; a figure that is none (NaN) is written as zero
std::string xmlSeconds(double seconds) {
  return std::isfinite(seconds) && seconds > 0 ? formatted("%.3f", seconds) : "0.000";
}

void writeCase(std::string& out, const TestCase& c, const std::string& classname) {
  out += "    <testcase classname=\"" + xmlEscaped(classname, true) + "\" name=\"" +
         xmlEscaped(c.name, true) + "\" time=\"" + xmlSeconds(c.time) + "\"";
  if (c.verdict == TestCase::Verdict::Passed) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  const std::string message = "message=\"" + xmlEscaped(c.message, true) + "\"";
  if (c.verdict == TestCase::Verdict::Skipped) {
    out += "      <skipped " + message + "/>\n";
  } else {
    const char* tag = c.verdict == TestCase::Verdict::Error ? "error" : "failure";
    out += std::string("      <") + tag + " " + message + " type=\"" + xmlEscaped(c.type, true) +
           "\">" + xmlEscaped(c.text, false) + "</" + tag + ">\n";
  }
  out += "    </testcase>\n";
}

std::string property(const char* name, const std::string& value) {
  return std::string("      <property name=\"") + name + "\" value=\"" + xmlEscaped(value, true) +
         "\"/>\n";
}

}  // namespace

int runExitCode(const Attempt& attempt) {
  if (attempt.replay())
    return attempt.simulation().stateHash() == attempt.replay()->final_hash ? kExitSuccess
                                                                            : kExitError;
  switch (attempt.result()) {
    case RunState::Success:
      return kExitSuccess;
    case RunState::Failure:
      return kExitFailure;
    case RunState::TimeOut:
      return kExitTimeOut;
    case RunState::Aborted:
      return kExitAborted;
    case RunState::Running:
      break;
  }
  return kExitStopped;
}

RunReport makeRunReport(const Attempt& attempt, const RunTimings& timings) {
  const Simulation& sim = attempt.simulation();
  const Scenario& scenario = attempt.scenario();
  const Pose pose = sim.vehicle().chassisPose();
  RunReport r;
  r.scenario_name = scenario.name, r.scenario_file = scenario.source_path;
  r.seed = scenario.sim.seed, r.step_hz = scenario.sim.step_hz;
  r.time_limit_s = scenario.sim.time_limit_s, r.state = attempt.result();
  r.result = attempt.resultName();
  if (const CriterionDef* abort = attempt.abortedBy())
    r.aborted_by = std::string("the criterion ") + metricName(abort->metric) + " reached " +
                   formatted("%g", *abort->abort_at);
  r.exit_code = runExitCode(attempt);
  r.seconds = sim.time(), r.steps = sim.stepCount(), r.tally = attempt.tally();
  r.state_hash = sim.stateHash();
  r.final_position = pose.position, r.final_yaw_deg = pose.yaw() * 180 / M_PI;
  for (const ObjectiveSnapshot& o : sim.objectives())
    r.objectives.push_back({o.description, o.limit, o.optional, o.state, o.settled_time});
  r.frame_ms = timings.frame_ms;
  const SimulationDef& def = sim.def();
  for (const Event& e : attempt.events())
    r.events.push_back({e, describeEvent(e, def),
                        e.prop().index < def.props.size() ? def.props[e.prop().index].name : ""});
  r.replay = attempt.replay() != nullptr;
  if (r.replay) r.recorded_hash = attempt.replay()->final_hash;
  return r;
}

std::string runReportJson(const RunReport& r) {
  Json out = {
      {"schema", "rcvsim-run/2"},
      {"scenario",
       {{"name", r.scenario_name},
        {"file", r.scenario_file},
        {"seed", r.seed},
        {"step_hz", finiteJson(r.step_hz)}}},
      {"result", r.result},
      {"exit_code", r.exit_code},
      {"distance_m", finiteJson(r.tally.distance_m)},
      {"tally", tallyJson(r.tally)},
      {"state_hash", hashToHex(r.state_hash)},
      {"seconds", finiteJson(r.seconds)},
      {"steps", r.steps},
      {"final_pose",
       {{"x", finiteJson(r.final_position.x())},
        {"y", finiteJson(r.final_position.y())},
        {"z", finiteJson(r.final_position.z())},
        {"yaw_deg", finiteJson(r.final_yaw_deg)}}},
      {"median_frame_ms",
       r.frame_ms.empty() ? Json(nullptr) : finiteJson(percentile(r.frame_ms, 0.5))},
      {"frame_ms", frameJson(r.frame_ms)},
      {"objectives", objectivesJson(r)},
      {"events", eventsJson(r)},
  };
  // text that is not UTF-8 (a scenario's own) is replaced rather than refused: the report
  // is written either way
  return out.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string runReportJUnit(const RunReport& r) {
  const std::vector<TestCase> cases = junitCases(r);
  int failures = 0, errors = 0, skipped = 0;
  for (const TestCase& c : cases) {
    failures += c.verdict == TestCase::Verdict::Failed;
    errors += c.verdict == TestCase::Verdict::Error;
    skipped += c.verdict == TestCase::Verdict::Skipped;
  }
  const std::string counts = "tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
                             xmlSeconds(r.seconds) + "\"";
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"rcvsim\" " + counts + ">\n";
  // a replayed scenario is named "run.rec#breach.toml": its test cases keep the scenario's
  // class name, so a CI history lines a replay up with the runs of the scenario
  const std::string file = r.scenario_file.substr(r.scenario_file.rfind('#') + 1);
  const std::string stem = std::filesystem::path(file).stem().string();
  const std::string suite = r.scenario_name.empty() ? stem : r.scenario_name;
  out += "  <testsuite name=\"" + xmlEscaped(suite, true) + "\" " + counts + ">\n";
  out += "    <properties>\n" + property("scenario_file", r.scenario_file) +
         property("seed", std::to_string(r.seed)) +
         property("step_hz", formatted("%g", r.step_hz)) + property("result", r.result) +
         property("impacts", std::to_string(r.tally.impacts)) +
         property("resets", std::to_string(r.tally.resets)) +
         property("distance_m", formatted("%.3f", r.tally.distance_m)) +
         property("exit_code", std::to_string(r.exit_code)) +
         property("state_hash", hashToHex(r.state_hash)) + "    </properties>\n";
  for (const TestCase& c : cases) writeCase(out, c, "rcvsim." + stem);
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace rcvsim
