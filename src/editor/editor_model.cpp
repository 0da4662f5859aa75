#include "rcvsim/editor/editor_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/editor/toml_text.h"

namespace rcvsim {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;
// a scenario file is read whole; the loader takes no more than this either
constexpr size_t kMaxFileBytes = 4u << 20;
// a heightmap or a model a copied scenario brings with it
constexpr size_t kMaxCopiedBytes = 256u << 20;
// a new zone's radius and a new lane's length (m): room for the vehicle to stand in and turn
constexpr double kNewZoneRadius = 3.0;
constexpr double kNewLaneLength = 20.0;
// a new speed limit: a walk, 4.5 km/h (m/s), between the MV-3's low and normal gears' top
// speeds, so it asks for care without being unmeetable; a new stop is held 3 s
constexpr double kNewSpeedLimit = 1.25;
constexpr double kNewHold = 3.0;

const char* arrayOf(EntityKind kind) {
  switch (kind) {
    case EntityKind::Prop:
      return "props";
    case EntityKind::Obstacle:
      return "obstacles";
    case EntityKind::Debris:
      return "debris";
    case EntityKind::ObjectiveZone:
      return "objectives";
    case EntityKind::SurfaceZone:
      return "surfaces";
    case EntityKind::Spawn:
    case EntityKind::LinkStation:
      break;
  }
  return "";
}

EntityShape boxShape(EntityId id, std::string table, std::string label, const Pose& pose,
                     const Vec3& size) {
  EntityShape e;
  e.id = id;
  e.table = std::move(table);
  e.label = std::move(label);
  e.centre = pose.position.head<2>();
  e.yaw_deg = pose.yaw() / kDeg;
  e.extent = size.head<2>();
  e.height = size.z();
  e.turns = e.resizes = true;
  return e;
}

EntityShape roundShape(EntityId id, std::string table, std::string label, GroundPoint centre,
                       double radius) {
  EntityShape e;
  e.id = id;
  e.table = std::move(table);
  e.label = std::move(label);
  e.centre = centre;
  e.extent = GroundPoint(2 * radius, 2 * radius);
  e.round = e.resizes = true;
  return e;
}

void addObjectiveZones(const Scenario& s, std::vector<EntityShape>& out) {
  for (size_t i = 0; i < s.sim.objectives.size(); ++i) {
    const Objective& o = s.sim.objectives[i];
    if (!o.zone || o.zone->shape == Region::Shape::Polygon || o.zone->shape == Region::Shape::Lane)
      continue;
    const Region& r = *o.zone;
    const std::string table = entryPath("objectives", i) + ".zone";
    const std::string label =
        std::string(objectiveKindName(o.kind)) + " zone" + (o.name.empty() ? "" : " " + o.name);
    const EntityId id{EntityKind::ObjectiveZone, i};
    if (r.shape == Region::Shape::Circle) {
      out.push_back(roundShape(id, table, label, r.centre, r.radius));
      continue;
    }
    Pose pose;
    pose.position = Vec3(r.centre.x(), r.centre.y(), 0);
    pose.orientation = yawRotation(r.yaw_deg * kDeg);
    out.push_back(boxShape(id, table, label, pose, Vec3(r.length, r.width, 0)));
  }
}

// whether a ground point lies in a shape's footprint, `slack` metres around it included
bool holds(const EntityShape& e, GroundPoint p, double slack) {
  const GroundPoint local = intoFootprint(e, p);
  if (e.round) return local.norm() <= 0.5 * e.extent.x() + slack;
  return std::abs(local.x()) <= 0.5 * e.extent.x() + slack &&
         std::abs(local.y()) <= 0.5 * e.extent.y() + slack;
}

std::vector<double> xyz(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

// a name not yet used by any prop: "barrel_3"
std::string freshName(const Scenario& s, const std::string& stem) {
  std::set<std::string> taken;
  for (const PropDef& p : s.sim.props) taken.insert(p.name);
  for (int n = 1;; ++n) {
    const std::string name = stem + "_" + std::to_string(n);
    if (!taken.count(name)) return name;
  }
}

// what a new obstacle of a kind measures: a step and a ramp the vehicle can climb, a bar it
// can cross, a wall-like block
Vec3 newObstacleSize(const std::string& kind) {
  if (kind == "step") return {2.0, 3.0, 0.3};
  if (kind == "bar") return {0.1, 3.0, 0.15};
  if (kind == "ramp") return {4.0, 3.0, 0.8};
  return {2.0, 0.5, 1.0};
}

std::string zoneLiteral(GroundPoint at) {
  return "{ x = " + tomlNumber(at.x()) + ", y = " + tomlNumber(at.y()) +
         ", radius = " + tomlNumber(kNewZoneRadius) + " }";
}

// the files a copied scenario names beside its source (a heightmap, a model), copied beside the
// copy under the same names: the loader looks for them in the scenario's own folder
Status copyNamedFiles(const std::string& text, const fs::path& from, const fs::path& to) {
  std::vector<std::string> paths = {"terrain.heightmap", "vehicle.file"};
  for (size_t i = 0; i < tomlEntryCount(text, "props"); ++i)
    paths.push_back(entryPath("props", i) + ".mesh");
  std::error_code error;
  if (fs::equivalent(from, to, error)) return Ok{};
  for (const std::string& path : paths) {
    const std::optional<std::string> written = tomlValueText(text, path);
    if (!written || written->size() < 2 || written->front() != '"') continue;
    const fs::path file = written->substr(1, written->size() - 2);
    if (file.is_absolute() || !fs::is_regular_file(from / file, error)) continue;
    Result<std::string> bytes =
        readFileLimited((from / file).string(), kMaxCopiedBytes, "copied file");
    if (!bytes) return bytes.errors();
    const fs::path target = to / file;
    if (fs::exists(target, error)) {
      Result<std::string> there = readFileLimited(target.string(), kMaxCopiedBytes, "copied file");
      if (there && there.value() == bytes.value()) continue;
      return Error{target.string(), 0, 0, path,
                   "is in the way of the copy's " + file.string() + "; move it or copy elsewhere"};
    }
    fs::create_directories(target.parent_path(), error);
    if (Status copied = writeFileAtomically(target.string(), bytes.value()); !copied) return copied;
  }
  return Ok{};
}

// a new scenario's name from its file's: "night_breach.toml" is "Night breach"
std::string titleFromFileName(const std::string& path) {
  std::string title = fs::path(path).stem().string();
  std::replace(title.begin(), title.end(), '_', ' ');
  std::replace(title.begin(), title.end(), '-', ' ');
  if (title.empty()) return "New exercise";
  title[0] = char(std::toupper(static_cast<unsigned char>(title[0])));
  return title;
}

constexpr const char* kEmptyYard =
    R"(# A new exercise: flat ground, the vehicle and a zone to reach. Edit it in the editor
# (rcvsim --edit) or by hand; scenarios/REFERENCE.md lists every key.
name = "New exercise"
description = "Drive to the marked zone."
time_limit_s = 300

[spawn]
x = 0.0
y = 0.0
yaw_deg = 0.0

[terrain.procedural]
amplitude = 0.0

[[objectives]]
kind = "reach_zone"
description = "Drive into the marked zone."
zone = { x = 12.0, y = 0.0, radius = 3.0 }
)";

}  // namespace

Result<std::string> scenarioFromTemplate(ScenarioTemplate kind, const std::string& source,
                                         const std::string& destination) {
  if (kind == ScenarioTemplate::EmptyYard)
    return setTomlValue(kEmptyYard, "name", tomlString(titleFromFileName(destination)));
  Result<std::string> text = readFileLimited(source, kMaxFileBytes, "scenario file");
  if (!text) return text.errors();
  const fs::path from = fs::path(source).parent_path();
  const fs::path to = fs::path(destination).parent_path();
  if (Status copied =
          copyNamedFiles(text.value(), from.empty() ? "." : from, to.empty() ? fs::path(".") : to);
      !copied)
    return copied.errors();
  return text;
}

Result<EditorModel> EditorModel::open(const std::string& path, const std::string& assets_dir) {
  Result<std::string> text = readFileLimited(path, kMaxFileBytes, "scenario file");
  if (!text) return text.errors();
  Result<EditorModel> model = create(path, std::move(text).value(), assets_dir);
  if (model) model->saved_text_ = model->text_;
  return model;
}

Result<EditorModel> EditorModel::create(const std::string& path, std::string text,
                                        const std::string& assets_dir) {
  EditorModel model;
  model.path_ = path;
  model.assets_dir_ = assets_dir;
  Result<Scenario> scenario = model.read(text);
  if (!scenario) return scenario.errors();
  model.scenario_ = std::move(scenario).value();
  model.text_ = std::move(text);
  return model;
}

Result<Scenario> EditorModel::read(const std::string& text) const {
  const fs::path folder = fs::path(path_).parent_path();
  return parseScenario(text, path_, folder.empty() ? "." : folder.string(), assets_dir_);
}

Status EditorModel::commit(const std::string& what, std::string text) {
  if (text == text_) return Ok{};
  Result<Scenario> scenario = read(text);
  if (!scenario) return scenario.errors();
  undo_.push_back({what, std::move(text_)});
  redo_.clear();
  text_ = std::move(text);
  scenario_ = std::move(scenario).value();
  ++revision_;
  return Ok{};
}

Status EditorModel::edit(const std::string& what, const std::vector<KeyChange>& changes) {
  std::string text = text_;
  for (const KeyChange& change : changes) {
    Result<std::string> changed = change.literal ? setTomlValue(text, change.path, *change.literal)
                                                 : removeTomlKey(text, change.path);
    if (!changed) {
      std::vector<Error> errors = changed.errors();
      for (Error& e : errors) e.file = path_;
      return errors;
    }
    text = std::move(changed).value();
  }
  return commit(what, std::move(text));
}

std::vector<EntityShape> EditorModel::entities() const {
  const Scenario& s = scenario_;
  std::vector<EntityShape> out;
  const TrackedVehicleSettings& v = s.sim.vehicle;
  // the vehicle's footprint: the hull's length, the tracks' outer width
  EntityShape spawn =
      boxShape({EntityKind::Spawn, 0}, "spawn", "spawn", s.sim.spawn,
               Vec3(v.hull_size.x(), v.track_gauge + v.track_width, v.hull_size.z()));
  spawn.resizes = false;
  out.push_back(spawn);
  for (size_t i = 0; i < s.sim.props.size(); ++i) {
    const PropDef& p = s.sim.props[i];
    out.push_back(boxShape({EntityKind::Prop, i}, entryPath("props", i),
                           "prop " + p.name + " (" + propKindName(p.kind) + ")", p.pose, p.size));
  }
  const std::vector<std::string> obstacle_kinds = obstacleKindNames();
  for (size_t i = 0; i < s.sim.world.obstacles.size(); ++i) {
    const ObstacleDef& o = s.sim.world.obstacles[i];
    const std::string& kind = obstacle_kinds.at(size_t(o.kind));
    out.push_back(boxShape({EntityKind::Obstacle, i}, entryPath("obstacles", i),
                           "obstacle " + (o.name.empty() ? kind : o.name + " (" + kind + ")"),
                           o.pose, o.size));
  }
  for (size_t i = 0; i < s.sim.world.debris.size(); ++i) {
    const DebrisFieldDef& d = s.sim.world.debris[i];
    out.push_back(roundShape({EntityKind::Debris, i}, entryPath("debris", i),
                             "rubble of " + std::to_string(d.count) + " pieces", d.centre.head<2>(),
                             d.radius));
  }
  addObjectiveZones(s, out);
  for (size_t i = 0; i < s.sim.surfaces.size(); ++i) {
    const SurfaceLayer& layer = s.sim.surfaces[i];
    if (!layer.zone) continue;
    out.push_back(roundShape({EntityKind::SurfaceZone, i}, entryPath("surfaces", i) + ".zone",
                             "surface " + layer.name, GroundPoint(layer.zone->x, layer.zone->y),
                             layer.zone->radius));
  }
  if (s.sim.link.kind != LinkKind::Off) {
    EntityShape station = roundShape({EntityKind::LinkStation, 0}, "link", "link station",
                                     s.sim.link.station.head<2>(), 1.0);
    station.resizes = false;
    station.height = s.sim.link.station.z();
    out.push_back(station);
  }
  return out;
}

std::optional<EntityShape> EditorModel::shapeOf(EntityId id) const {
  for (EntityShape& e : entities())
    if (e.id == id) return std::move(e);
  return std::nullopt;
}

std::optional<EntityId> EditorModel::pick(GroundPoint point, double slack) const {
  std::optional<EntityId> best;
  double best_area = 0.0;
  for (const EntityShape& e : entities()) {
    if (!holds(e, point, slack)) continue;
    const double area = e.extent.x() * e.extent.y();
    if (!best || area < best_area) best = e.id, best_area = area;
  }
  return best;
}

Status EditorModel::move(EntityId id, GroundPoint at, bool onto_ground) {
  const std::optional<EntityShape> e = shapeOf(id);
  if (!e) return Error{path_, 0, 0, "", "nothing to move"};
  if (id.kind == EntityKind::LinkStation) {
    const Vec3 station = scenario_.sim.link.station;
    return edit("move the link station",
                {{"link.station", tomlNumbers({at.x(), at.y(), station.z()})}});
  }
  std::vector<KeyChange> changes = {{e->table + ".x", tomlNumber(at.x())},
                                    {e->table + ".y", tomlNumber(at.y())}};
  if (onto_ground && id.kind == EntityKind::Prop)
    changes.push_back({e->table + ".z", std::nullopt});
  return edit("move " + e->table, changes);
}

Status EditorModel::turn(EntityId id, double yaw_deg) {
  const std::optional<EntityShape> e = shapeOf(id);
  if (!e || !e->turns) return Error{path_, 0, 0, "", "it has no heading to turn"};
  // the file's range is ±360; a heading is written in (-180, 180]
  const double yaw = std::remainder(yaw_deg, 360.0);
  return edit("turn " + e->table, {{e->table + ".yaw_deg", tomlNumber(yaw)}});
}

Status EditorModel::resize(EntityId id, GroundPoint extent) {
  const std::optional<EntityShape> e = shapeOf(id);
  if (!e || !e->resizes) return Error{path_, 0, 0, "", "it has no size to change"};
  if (e->round)
    return edit("resize " + e->table, {{e->table + ".radius", tomlNumber(0.5 * extent.x())}});
  if (id.kind == EntityKind::ObjectiveZone)
    return edit("resize " + e->table, {{e->table + ".length", tomlNumber(extent.x())},
                                       {e->table + ".width", tomlNumber(extent.y())}});
  return edit("resize " + e->table,
              {{e->table + ".size", tomlNumbers({extent.x(), extent.y(), e->height})}});
}

Status EditorModel::append(const std::string& what, const std::string& array,
                           const std::vector<TomlKeyValue>& keys) {
  Result<std::string> text = appendTomlEntry(text_, array, keys);
  if (!text) return text.errors();
  return commit(what, std::move(text).value());
}

Result<EntityId> EditorModel::added(EntityKind kind, size_t count_before, const Status& made) {
  if (!made) return made.errors();
  return EntityId{kind, count_before};
}

Result<EntityId> EditorModel::addProp(const std::string& kind, GroundPoint at) {
  const size_t before = scenario_.sim.props.size();
  return added(EntityKind::Prop, before,
               append("add a " + kind, "props",
                      {{"name", tomlString(freshName(scenario_, kind))},
                       {"kind", tomlString(kind)},
                       {"x", tomlNumber(at.x())},
                       {"y", tomlNumber(at.y())}}));
}

Result<EntityId> EditorModel::addObstacle(const std::string& kind, GroundPoint at) {
  const size_t before = scenario_.sim.world.obstacles.size();
  const Vec3 size = newObstacleSize(kind);
  return added(EntityKind::Obstacle, before,
               append("add a " + kind, "obstacles",
                      {{"kind", tomlString(kind)},
                       {"x", tomlNumber(at.x())},
                       {"y", tomlNumber(at.y())},
                       {"size", tomlNumbers(xyz(size))}}));
}

Result<EntityId> EditorModel::addDebris(GroundPoint at) {
  const size_t before = scenario_.sim.world.debris.size();
  return added(EntityKind::Debris, before,
               append("add rubble", "debris",
                      {{"count", "100"},
                       {"x", tomlNumber(at.x())},
                       {"y", tomlNumber(at.y())},
                       {"radius", "3.0"}}));
}

Result<EntityId> EditorModel::addSurface(const std::string& ground, GroundPoint at) {
  const size_t before = scenario_.sim.surfaces.size();
  std::set<std::string> taken;
  for (const SurfaceLayer& layer : scenario_.sim.surfaces) taken.insert(layer.name);
  std::string name = ground;
  for (int n = 2; taken.count(name); ++n) name = ground + "_" + std::to_string(n);
  return added(
      EntityKind::SurfaceZone, before,
      append(
          "add a " + ground + " surface", "surfaces",
          {{"name", tomlString(name)}, {"ground", tomlString(ground)}, {"zone", zoneLiteral(at)}}));
}

Result<size_t> EditorModel::addObjective(const std::string& kind, GroundPoint at,
                                         const std::string& target) {
  std::vector<TomlKeyValue> keys = {{"kind", tomlString(kind)}};
  const size_t before = scenario_.sim.objectives.size();
  std::optional<ObjectiveKind> parsed;
  for (size_t k = 0; k < objectiveKindNames().size(); ++k)
    if (kind == objectiveKindName(static_cast<ObjectiveKind>(k)))
      parsed = static_cast<ObjectiveKind>(k);
  if (!parsed) return Error{path_, 0, 0, "objectives[].kind", "no objective kind " + quote(kind)};
  const std::vector<std::string> allowed = objectiveKeys(*parsed);
  auto takes_key = [&](const char* key) {
    return std::count(allowed.begin(), allowed.end(), key) > 0;
  };
  if (takes_key("target")) keys.push_back({"target", tomlString(target)});
  if (takes_key("lane")) {
    keys.push_back({"lane", "{ points = [" + tomlNumbers({at.x(), at.y()}) + ", " +
                                tomlNumbers({at.x() + kNewLaneLength, at.y()}) + "] }"});
  } else if (takes_key("zone") && *parsed != ObjectiveKind::MaxSpeed) {
    // a speed limit may take a zone too, but applies everywhere until one is given
    keys.push_back({"zone", zoneLiteral(at)});
  }
  if (takes_key("speed")) keys.push_back({"speed", tomlNumber(kNewSpeedLimit)});
  if (takes_key("hold_s")) keys.push_back({"hold_s", tomlNumber(kNewHold)});
  if (Status made = append("add a " + kind + " objective", "objectives", keys); !made)
    return made.errors();
  return before;
}

Result<size_t> EditorModel::addCriterion(const std::string& metric) {
  const size_t before = scenario_.criteria.size();
  if (Status made = append("add a " + metric + " criterion", "criteria",
                           {{"metric", tomlString(metric)}, {"success", "0"}, {"deduction", "10"}});
      !made)
    return made.errors();
  return before;
}

Status EditorModel::removeEntry(const std::string& array, size_t index) {
  Result<std::string> text = removeTomlEntry(text_, array, index);
  if (!text) return text.errors();
  return commit("remove " + entryPath(array, index), std::move(text).value());
}

Status EditorModel::remove(EntityId id) {
  if (id.kind == EntityKind::Spawn)
    return Error{path_, 0, 0, "spawn", "the vehicle must start somewhere: move it instead"};
  if (id.kind == EntityKind::LinkStation) return edit("remove the link", {{"link", std::nullopt}});
  return removeEntry(arrayOf(id.kind), id.index);
}

std::vector<std::string> EditorModel::keysOf(const std::string& table) const {
  // "props[2]" is read as "props[]" is: the loader's key list names entries without an index
  std::string pattern = table;
  if (const size_t open = pattern.find('['); open != std::string::npos)
    pattern = pattern.substr(0, open) + "[]" + pattern.substr(pattern.find(']', open) + 1);
  const std::string prefix = pattern.empty() ? "" : pattern + ".";
  std::vector<std::string> allowed;
  if (pattern == "objectives[]") {
    const size_t index = std::stoul(table.substr(table.find('[') + 1));
    if (index < scenario_.sim.objectives.size())
      allowed = objectiveKeys(scenario_.sim.objectives[index].kind);
  }
  // the loader's key list is the same every time; the forms ask for it every frame
  static const std::vector<std::string> kKeyPaths = scenarioKeyPaths();
  std::vector<std::string> keys;
  for (const std::string& path : kKeyPaths) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = path.substr(prefix.size());
    // a table's own keys, its sub-tables' dotted; not an array of tables inside it
    if (key.find('[') != std::string::npos) continue;
    if (prefix.empty() && key.find('.') != std::string::npos) continue;
    const std::string head = key.substr(0, key.find('.'));
    if (!allowed.empty() && !std::count(allowed.begin(), allowed.end(), head)) continue;
    keys.push_back(key);
  }
  return keys;
}

std::optional<std::string> EditorModel::valueOf(const std::string& path) const {
  return tomlValueText(text_, path);
}

bool EditorModel::undo() {
  return travel(undo_, redo_);
}

bool EditorModel::redo() {
  return travel(redo_, undo_);
}

// the last step of `from` taken: its text back, and the text it replaces onto `to`
bool EditorModel::travel(std::vector<Step>& from, std::vector<Step>& to) {
  if (from.empty()) return false;
  Step step = std::move(from.back());
  from.pop_back();
  to.push_back({step.what, std::move(text_)});
  text_ = std::move(step.text);
  // it read before: it reads again
  scenario_ = read(text_).value();
  ++revision_;
  return true;
}

Status EditorModel::save() {
  if (Status written = writeFileAtomically(path_, text_); !written) return written;
  saved_text_ = text_;
  return Ok{};
}

Status EditorModel::saveAs(const std::string& path) {
  const std::string before = path_;
  path_ = path;
  Result<Scenario> scenario = read(text_);
  if (!scenario) {
    path_ = before;
    return scenario.errors();
  }
  if (Status saved = save(); !saved) {
    path_ = before;
    return saved;
  }
  scenario_ = std::move(scenario).value();
  return Ok{};
}

GroundPoint intoFootprint(const EntityShape& shape, GroundPoint world) {
  const GroundPoint d = world - shape.centre;
  const double c = std::cos(shape.yaw_deg * kDeg), s = std::sin(shape.yaw_deg * kDeg);
  return GroundPoint(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

GroundPoint outOfFootprint(const EntityShape& shape, GroundPoint local) {
  const double c = std::cos(shape.yaw_deg * kDeg), s = std::sin(shape.yaw_deg * kDeg);
  return shape.centre + GroundPoint(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

std::string entryPath(const std::string& array, size_t index) {
  return array + "[" + std::to_string(index) + "]";
}

std::string keyPath(const std::string& table, const std::string& key) {
  return table.empty() ? key : table + "." + key;
}

GroundPoint snapToGrid(GroundPoint point, double grid) {
  if (grid <= 0) return point;
  return GroundPoint(std::round(point.x() / grid) * grid, std::round(point.y() / grid) * grid);
}

}  // namespace rcvsim
