#include "report.h"

#include <filesystem>

#include "attempt.h"
#include "expert.h"
#include "rcvsim/core/files.h"
#include "rcvsim/sim/simulation.h"
#include "report_page.h"
#include "run_report.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

constexpr const char* kChartJs = "/usr/share/javascript/chart.js/chart.min.js";

Json pointsJson(const std::vector<Eigen::Vector2d>& points) {
  Json out = Json::array();
  for (const Eigen::Vector2d& p : points) out.push_back({finiteJson(p.x()), finiteJson(p.y())});
  return out;
}

template <typename T>
Json numbers(const std::vector<T>& values) {
  Json out = Json::array();
  for (const T& v : values) out.push_back(finiteJson(double(v)));
  return out;
}

Json scenarioJson(const Attempt& attempt) {
  const Scenario& s = attempt.scenario();
  const SimulationDef& def = attempt.simulation().def();
  return {{"name", s.name},
          {"file", scenarioFileName(s)},
          {"seed", def.seed},
          {"step_hz", def.step_hz},
          {"vehicle", fs::path(s.vehicle_path).stem().string()},
          {"time_limit_s", def.time_limit_s},
          {"conditions",
           {{"dust", def.dust.enabled},
            {"dust_density", def.dust.density},
            {"fog_density", s.environment.fog_density},
            {"time_of_day_h", s.environment.time_of_day_h},
            {"wind_mps", finiteJson(def.wind.norm())}}}};
}

// whose attempt it is: null for one that goes to no records
Json traineeJson(const AttemptOwner& owner) {
  if (owner.trainee.empty()) return nullptr;
  return {{"name", owner.trainee},
          {"course", owner.course},
          {"course_name", owner.course_name},
          {"exercise", owner.exercise},
          {"exercise_name", owner.exercise_name}};
}

Json scoreJson(const Assessment& a) {
  Json skills = Json::object();
  for (int i = 0; i < kSkillCount; ++i)
    skills[skillName(Skill(i))] =
        a.skills[size_t(i)] ? finiteJson(*a.skills[size_t(i)]) : Json(nullptr);
  return {{"total", finiteJson(a.total)}, {"skills", skills}, {"lines", a.lines}};
}

Json criteriaJson(const Assessment& a) {
  Json out = Json::array();
  const auto optional = [](const std::optional<double>& v) {
    return v ? finiteJson(*v) : Json(nullptr);
  };
  for (const CriterionResult& r : a.criteria) {
    const CriterionDef& c = r.def;
    out.push_back({{"metric", metricName(c.metric)},
                   {"skill", skillName(c.skill)},
                   {"weight", c.weight},
                   {"higher_is_better", higherIsBetter(c.metric) && !c.band},
                   {"success", c.success},
                   {"acceptable", optional(c.acceptable)},
                   {"actual", finiteJson(r.actual)},
                   {"score", finiteJson(r.score)},
                   {"band", c.band ? Json::array({c.band->first, c.band->second}) : Json(nullptr)},
                   {"deduction", optional(c.deduction)},
                   {"abort", optional(c.abort_at)},
                   {"why", r.why}});
  }
  return out;
}

Json metricsJson(const RunMetrics& m, const std::vector<std::string>& views) {
  Json by_target = Json::object();
  for (const Collision& k : m.collisions) by_target[k.target] = by_target.value(k.target, 0) + 1;
  Json camera_time = Json::object();
  for (size_t v = 0; v < views.size() && v < m.camera_time_s.size(); ++v)
    camera_time[views[v]] = finiteJson(m.camera_time_s[v]);
  return {
      {"time_s", finiteJson(m.time_s)},
      {"distance_m", finiteJson(m.distance_m)},
      {"max_speed_mps", finiteJson(m.max_speed_mps)},
      {"mean_speed_mps", finiteJson(m.mean_speed_mps)},
      {"impacts", m.collisions.size()},
      {"apparatus_contacts", m.apparatus_contacts},
      {"impacts_by_severity", {{"light", m.light}, {"moderate", m.moderate}, {"severe", m.severe}}},
      {"impacts_by_target", by_target},
      {"max_tilt_deg", finiteJson(m.max_tilt_deg)},
      {"tilt_warning_s", finiteJson(m.tilt_warning_s)},
      {"lane_deviation_m", finiteJson(m.lane_deviation_m)},
      {"expert_deviation_m", finiteJson(m.expert_deviation_m)},
      {"idle_s", finiteJson(m.idle_s)},
      {"steering_reversals", m.steering_reversals},
      {"gear_changes", m.gear_changes},
      {"handbrake_uses", m.handbrake_uses},
      {"rope_over_tension_s", finiteJson(m.rope_over_tension_s)},
      {"broken_not_target", m.broken_not_target},
      {"resets", m.resets},
      {"camera_switches", m.camera_switches},
      {"camera_time_s", camera_time},
      {"objectives_met_pct", finiteJson(m.objectives_met_pct)},
      {"repetitions", m.repetitions},
      {"repetition_faults", m.repetition_faults},
      {"repetition_time_s", finiteJson(m.repetition_time_s)}};
}

Json objectivesJson(const SimulationDef& def, const std::vector<ObjectiveSnapshot>& objectives) {
  Json out = Json::array();
  for (size_t i = 0; i < objectives.size() && i < def.objectives.size(); ++i) {
    const ObjectiveSnapshot& o = objectives[i];
    Json entry = {{"description", o.description},
                  {"kind", objectiveKindName(def.objectives[i].kind)},
                  {"state", objectiveStateName(o.state)},
                  {"settled_s", o.settled_time >= 0 ? finiteJson(o.settled_time) : Json(nullptr)},
                  {"optional", o.optional}};
    if (def.objectives[i].kind == ObjectiveKind::RepeatLane) {
      entry["repetitions"] = o.repetitions;
      entry["repetitions_asked"] = def.objectives[i].repetitions;
      entry["faults"] = o.repetition_faults;
      entry["mean_repetition_s"] = finiteJson(o.repetition_time_s);
    }
    out.push_back(std::move(entry));
  }
  return out;
}

Json poseJson(const Pose& pose) {
  return {{"x", finiteJson(pose.position.x())},
          {"y", finiteJson(pose.position.y())},
          {"yaw_deg", finiteJson(pose.yaw() * 180 / M_PI)}};
}

// a prop's footprint where it started and where it ended (none once broken or lost), and how
// it ended: the map draws each at its size and heading
Json propJson(const Simulation& sim, const PropDef& p) {
  const PropState* state = sim.prop(p.name);
  const bool whole = state && !state->broken && !state->lost && state->body.valid();
  const std::string fate = !state           ? "whole"
                           : state->broken  ? "broken"
                           : state->lost    ? "lost"
                           : state->carried ? "carried"
                           : state->towed   ? "towed"
                                            : "whole";
  return {{"name", p.name},
          {"size", {p.size.x(), p.size.y()}},
          {"start", poseJson(p.pose)},
          {"end", whole ? poseJson(sim.physics().pose(state->body)) : Json(nullptr)},
          {"state", fate}};
}

Json mapJson(const Simulation& sim, const std::vector<ObjectiveSnapshot>& objectives) {
  const Heightfield& t = sim.terrain();
  Json zones = Json::array(), props = Json::array(), obstacles = Json::array();
  for (const ObjectiveSnapshot& o : objectives)
    if (o.zone)
      zones.push_back({{"outline", pointsJson(o.zone->outline)},
                       {"state", objectiveStateName(o.state)},
                       {"no_go", o.zone->no_go},
                       {"lane", o.zone->lane}});
  for (const PropDef& p : sim.def().props) props.push_back(propJson(sim, p));
  for (const ObstacleDef& o : sim.def().world.obstacles)
    obstacles.push_back({{"name", o.name},
                         {"x", o.pose.position.x()},
                         {"y", o.pose.position.y()},
                         {"size", {o.size.x(), o.size.y()}},
                         {"yaw_deg", finiteJson(o.pose.yaw() * 180 / M_PI)}});
  return {{"bounds", {t.minX(), t.minY(), t.minX() + t.width(), t.minY() + t.depth()}},
          {"zones", zones},
          {"props", props},
          {"obstacles", obstacles}};
}

Json seriesJson(const RunSeries& s) {
  return {{"dt_s", s.dt_s},
          {"t", numbers(s.t)},
          {"x", numbers(s.x)},
          {"y", numbers(s.y)},
          {"speed_mps", numbers(s.speed_mps)},
          {"throttle", numbers(s.throttle)},
          {"steering", numbers(s.steering)},
          {"roll_deg", numbers(s.roll_deg)},
          {"pitch_deg", numbers(s.pitch_deg)},
          {"camera", s.camera}};
}

Json expertJson(const std::optional<ExpertPath>& expert) {
  if (!expert) return nullptr;
  std::vector<double> x, y;
  for (const Eigen::Vector2d& p : expert->points) x.push_back(p.x()), y.push_back(p.y());
  return {{"file", fs::path(expert->file).filename().string()},
          {"time_s", finiteJson(expert->time_s)},
          {"x", numbers(x)},
          {"y", numbers(y)}};
}

// what others did in the run, by who and what: the failsafe's stops, the instructor's faults,
// the guard's resets; none of it is scored
Json othersJson(const std::vector<Event>& events) {
  Json out = Json::object();
  for (const Event& e : events) {
    if (e.source == EventSource::Trainee || e.source == EventSource::System) continue;
    Json& by_source = out[eventSourceName(e.source)];
    if (by_source.is_null()) by_source = Json::object();
    by_source[eventKindName(e.kind())] = by_source.value(eventKindName(e.kind()), 0) + 1;
  }
  return out;
}

Json eventsJson(const std::vector<Event>& events, const SimulationDef& def) {
  Json out = Json::array();
  for (const Event& e : events)
    out.push_back({{"t", finiteJson(e.time)},
                   {"kind", eventKindName(e.kind())},
                   {"source", eventSourceName(e.source)},
                   {"text", describeEvent(e, def)},
                   {"x", finiteJson(e.position.x())},
                   {"y", finiteJson(e.position.y())}});
  return out;
}

}  // namespace

std::string chartJsPath() {
  return kChartJs;
}

Json reportJson(const Attempt& attempt) {
  const Assessment& a = attempt.assessment();
  const Simulation& sim = attempt.simulation();
  const std::vector<ObjectiveSnapshot> objectives = sim.objectives();
  const std::vector<std::string> views = viewNames(sim.def());
  return {{"schema", "rcvsim-report"},
          {"version", 2},
          {"scenario", scenarioJson(attempt)},
          {"attempt", attempt.number()},
          {"attempt_id", attempt.id()},
          {"started_at", attempt.startedAt()},
          {"ended_at", utcNow()},
          {"station", stationName()},
          {"trainee", traineeJson(attempt.owner())},
          {"notes", attempt.notes()},
          {"result", attempt.resultName()},
          {"abort", a.abort},
          {"tally", tallyJson(a.tally)},
          {"score", scoreJson(a)},
          {"criteria", criteriaJson(a)},
          {"metrics", metricsJson(a.metrics, views)},
          {"objectives", objectivesJson(sim.def(), objectives)},
          {"map", mapJson(sim, objectives)},
          {"series", seriesJson(a.series)},
          {"cameras", views},
          {"expert", expertJson(a.expert)},
          {"events", eventsJson(a.events, sim.def())},
          {"not_the_trainees", othersJson(a.events)}};
}

Json scoreSummary(const Json& report) {
  Json out = Json::object();
  for (const char* key :
       {"scenario", "result", "abort", "tally", "score", "criteria", "metrics", "objectives"})
    out[key] = report.at(key);
  return out;
}

Status writeReportFolder(const std::string& dir, const Attempt& attempt, const AppPaths& paths) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return Error{dir, 0, 0, "--report", "cannot create the folder: " + error.message()};
  const Json report = reportJson(attempt);
  if (Status s = writeFileAtomically(dir + "/report.json", report.dump(2) + "\n"); !s) return s;
  if (!attempt.replay())
    if (Status s = writeRecording(dir + "/run.rec", attempt.recording()); !s) return s;
  return writeReportPage(dir + "/report.html", report,
                         paths.assets + "/report/report_template.html", kChartJs);
}

}  // namespace rcvsim
