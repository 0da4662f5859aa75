#include "station_bridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "json_values.h"
#include "rcvsim/core/tilt.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kStateInterval = std::chrono::milliseconds(100);
// the trainee's view as the station shows it (px): some 600 px wide on the page, and a quarter
// of a 720p frame's pixels to read back (a full one cost the frame 9 ms in five)
constexpr int kFeedWidth = 640;
constexpr auto kPictureInterval = std::chrono::milliseconds(200);
// a point of the path each half metre travelled; the newest thousands are kept
constexpr double kPathStep = 0.5;
constexpr size_t kMaxPathPoints = 4000;
// the events the page lists: the last ones of the run
constexpr size_t kShownEvents = 40;
// trees and rocks on the map: enough for a forest's edge without a megabyte of JSON
constexpr size_t kMaxMapPlants = 3000;

double headingDeg(const Pose& pose) {
  const Vec3 forward = pose.orientation * Vec3::UnitX();
  return std::atan2(forward.y(), forward.x()) * 180.0 / M_PI;
}

Json xy(double x, double y) {
  return Json::array({std::round(x * 100) / 100, std::round(y * 100) / 100});
}

const char* phaseName(SessionPhase phase) {
  switch (phase) {
    case SessionPhase::Loading:
      return "loading";
    case SessionPhase::Briefing:
      return "briefing";
    case SessionPhase::Driving:
      return "driving";
    case SessionPhase::Paused:
      return "paused";
    case SessionPhase::Ended:
      return "ended";
  }
  return "loading";
}

Json objectivesJson(const std::vector<ObjectiveSnapshot>& objectives) {
  Json out = Json::array();
  for (const ObjectiveSnapshot& o : objectives)
    out.push_back({{"description", o.description},
                   {"state", objectiveStateName(o.state)},
                   {"limit", o.limit},
                   {"optional", o.optional},
                   {"progress", finiteJson(o.progress)}});
  return out;
}

Json zonesJson(const std::vector<ObjectiveSnapshot>& objectives) {
  Json out = Json::array();
  for (const ObjectiveSnapshot& o : objectives) {
    if (!o.zone) continue;
    Json ring = Json::array();
    for (const Eigen::Vector2d& p : o.zone->outline) ring.push_back(xy(p.x(), p.y()));
    out.push_back({{"outline", ring},
                   {"no_go", o.zone->no_go},
                   {"lane", o.zone->lane},
                   {"objective", o.description}});
  }
  return out;
}

// where each prop is now, from the snapshot's bodies
Json propsJson(const Simulation& sim, const SimSnapshot& snapshot) {
  std::map<uint32_t, const BodySnapshot*> bodies;
  for (const BodySnapshot& b : snapshot.bodies) bodies[b.id.index] = &b;
  Json out = Json::array();
  for (const PropDef& def : sim.def().props) {
    const PropState* prop = sim.prop(def.name);
    if (!prop) continue;
    Pose pose = def.pose;
    if (const auto it = bodies.find(prop->body.index); prop->body.valid() && it != bodies.end())
      pose = it->second->pose;
    const char* state = prop->broken    ? "broken"
                        : prop->lost    ? "lost"
                        : prop->carried ? "carried"
                        : prop->towed   ? "towed"
                                        : "standing";
    out.push_back({{"name", def.name},
                   {"at", xy(pose.position.x(), pose.position.y())},
                   {"heading_deg", std::round(headingDeg(pose))},
                   {"state", state}});
  }
  return out;
}

Json eventsJson(const std::vector<Event>& events, const SimulationDef& def) {
  Json out = Json::array();
  const size_t first = events.size() > kShownEvents ? events.size() - kShownEvents : 0;
  for (size_t i = first; i < events.size(); ++i) {
    const Event& e = events[i];
    if (eventKindInfo(e.kind()).role == EventRole::Control) continue;
    out.push_back({{"time_s", std::round(e.time * 100) / 100},
                   {"kind", eventKindName(e.kind())},
                   {"source", eventSourceName(e.source)},
                   {"text", describeEvent(e, def)}});
  }
  return out;
}

// the map's JSON: the area, obstacles, props, zones, trees and rocks, the link's station
std::string mapJson(const Simulation& sim, const Scenario& scenario,
                    const std::vector<std::string>& cameras) {
  const Heightfield& terrain = sim.terrain();
  Json obstacles = Json::array();
  for (const ObstacleDef& o : sim.def().world.obstacles)
    obstacles.push_back({{"at", xy(o.pose.position.x(), o.pose.position.y())},
                         {"size", xy(o.size.x(), o.size.y())},
                         {"heading_deg", std::round(headingDeg(o.pose))},
                         {"name", o.name}});
  Json props = Json::array();
  for (const PropDef& p : sim.def().props)
    props.push_back(
        {{"name", p.name}, {"kind", propKindName(p.kind)}, {"size", xy(p.size.x(), p.size.y())}});
  Json plants = Json::array();
  for (const Plant& p : sim.plants()) {
    if (plants.size() >= kMaxMapPlants) break;
    if (p.kind == PlantKind::Tree || p.kind == PlantKind::Rock)
      plants.push_back(
          {{"at", xy(p.position.x(), p.position.y())}, {"kind", plantKindName(p.kind)}});
  }
  Json map = {{"scenario", scenario.name},
              {"area",
               {{"min", xy(terrain.minX(), terrain.minY())},
                {"max", xy(terrain.minX() + terrain.width(), terrain.minY() + terrain.depth())}}},
              {"obstacles", obstacles},
              {"props", props},
              {"plants", plants},
              {"zones", zonesJson(sim.objectives())},
              {"cameras", cameras},
              {"spawn", xy(sim.def().spawn.position.x(), sim.def().spawn.position.y())}};
  const LinkSettings& link = sim.def().link;
  if (link.kind != LinkKind::Off) map["link_station"] = xy(link.station.x(), link.station.y());
  return map.dump();
}

}  // namespace

Result<std::unique_ptr<StationBridge>> StationBridge::start(const std::string& address,
                                                            int max_clients, const AppPaths& paths,
                                                            const Scenario& scenario,
                                                            const Simulation& simulation) {
  Result<std::pair<std::string, int>> where = parseHostPort(address, "--station");
  if (!where) return where.errors();
  StationSettings settings;
  settings.host = where->first;
  settings.port = where->second;
  settings.max_clients = max_clients;
  settings.page_dir = paths.assets + "/station";
  for (const CameraMount& camera : scenario.sim.vehicle.cameras)
    settings.cameras.push_back(camera.name);
  Result<std::unique_ptr<StationServer>> server = StationServer::start(settings);
  if (!server) return server.errors();
  auto bridge =
      std::unique_ptr<StationBridge>(new StationBridge(std::move(server).value(), scenario));
  bridge->server_->publishMap(mapJson(simulation, scenario, settings.cameras));
  const std::string& token = bridge->token();
  std::printf("station      %s%s\n", bridge->server_->url().c_str(),
              token.empty() ? "" : ("?token=" + token).c_str());
  if (!token.empty())
    std::printf("station      its API needs \"Authorization: Bearer %s\"\n", token.c_str());
  std::fflush(stdout);
  return bridge;
}

void StationBridge::publish(const Attempt& attempt, const StationScene& scene, Renderer* renderer,
                            bool now_anyway) {
  const Clock::time_point now = Clock::now();
  const Simulation& sim = attempt.simulation();
  // each frame only the chassis, for the path; the whole snapshot when the state is due
  const Vec3 at = sim.vehicle().chassisPose().position;
  if (path_.empty() ||
      std::hypot(at.x() - path_.back().first, at.y() - path_.back().second) >= kPathStep) {
    path_.emplace_back(at.x(), at.y());
    if (path_.size() > kMaxPathPoints) path_.erase(path_.begin());
  }
  if (renderer && cadence_.picturesDue(now, server_->feedsWatched()))
    publishFeedPictures(*server_, *renderer, scenario_.sim.vehicle.cameras.size());
  if (!cadence_.stateDue(now) && !now_anyway) return;
  const SimSnapshot snapshot = sim.snapshot();
  const Pose& chassis = snapshot.vehicle.chassis;
  const Tilt tilt =
      tiltOf(chassis, sim.def().vehicle.tipOverRollDeg(), sim.def().vehicle.tipOverPitchDeg());
  const LinkSnapshot& link = snapshot.link;
  Json path = Json::array();
  for (const auto& [x, y] : path_) path.push_back(xy(x, y));
  const Assessment& assessment = attempt.assessment();
  Json criteria = Json::array();
  for (const CriterionResult& c : assessment.criteria)
    criteria.push_back({{"metric", metricName(c.def.metric)},
                        {"score", finiteJson(std::round(c.score * 10) / 10)},
                        {"why", c.why}});
  const double limit = snapshot.time_limit;
  Json state = {
      {"time_s", std::round(sim.time() * 100) / 100},
      {"step", sim.stepCount()},
      {"phase", phaseName(scene.phase)},
      {"result", attempt.over() ? attempt.resultName() : "running"},
      {"attempt", attempt.number()},
      {"trainee", scene.trainee},
      {"exercise", scene.exercise},
      {"scenario", scenario_.name},
      {"takes_commands", scene.takes_commands},
      {"main_view", scene.main_view},
      {"pose",
       {{"at", xy(chassis.position.x(), chassis.position.y())},
        {"heading_deg", std::round(headingDeg(chassis) * 10) / 10},
        {"roll_deg", finiteJson(std::round(tilt.roll_deg * 10) / 10)},
        {"pitch_deg", finiteJson(std::round(tilt.pitch_deg * 10) / 10)}}},
      {"tilt_risk", finiteJson(tilt.risk)},
      {"speed_kmh", finiteJson(std::round(snapshot.vehicle.ground_speed * 36) / 10)},
      {"gear", snapshot.vehicle.gear == Gear::Low ? "low" : "normal"},
      {"handbrake", snapshot.vehicle.handbrake},
      {"link",
       {{"kind", linkKindName(link.settings.kind)},
        {"connected", link.connected},
        {"quality", finiteJson(link.quality)},
        {"margin_db", finiteJson(link.margin_db)},
        {"failsafe", link.control_stopped}}},
      {"time_left_s", limit > 0 ? finiteJson(std::max(0.0, limit - sim.time())) : Json(nullptr)},
      {"objectives", objectivesJson(snapshot.objectives)},
      {"score", finiteJson(std::round(assessment.total * 10) / 10)},
      {"criteria", criteria},
      {"events", eventsJson(attempt.events(), sim.def())},
      {"path", path},
      {"props", propsJson(sim, snapshot)},
      {"clients", server_->counts().streams},
  };
  server_->publishState(state.dump());
}

bool PublishCadence::stateDue(Clock::time_point now) {
  if (now - last_state_ < kStateInterval) return false;
  last_state_ = now;
  return true;
}

bool PublishCadence::picturesDue(Clock::time_point now, bool watched) {
  if (!watched || now - last_pictures_ < kPictureInterval) return false;
  last_pictures_ = now;
  return true;
}

void publishFeedPictures(StationServer& server, Renderer& renderer, size_t cameras) {
  const auto toPicture = [](Image image) {
    return StationPicture{image.width, image.height, std::move(image.rgba)};
  };
  server.publishPicture("main", toPicture(renderer.readFramebuffer(kFeedWidth)));
  const std::vector<std::string>& names = renderer.viewNames();
  std::vector<int> views;
  for (size_t i = 0; i < cameras && i < names.size(); ++i) views.push_back(int(i));
  std::vector<Image> slots = renderer.readSlotImages(views);
  // every camera side by side as well: a page fetches one picture for all of them, not one each
  StationPicture strip;
  for (const Image& slot : slots) {
    strip.width += slot.width;
    strip.height = std::max(strip.height, slot.height);
  }
  strip.rgba.assign(size_t(strip.width) * size_t(strip.height) * 4, 0);
  int x = 0;
  for (const Image& slot : slots) {
    for (int y = 0; y < slot.height; ++y)
      std::copy_n(slot.at(0, y), size_t(slot.width) * 4,
                  strip.rgba.data() + (size_t(y) * size_t(strip.width) + size_t(x)) * 4);
    x += slot.width;
  }
  if (!slots.empty()) server.publishPicture("cameras", std::move(strip));
  for (size_t i = 0; i < slots.size(); ++i)
    server.publishPicture(names[i], toPicture(std::move(slots[i])));
}

}  // namespace rcvsim
