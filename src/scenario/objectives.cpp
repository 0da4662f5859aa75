// Reading a scenario's objectives and their regions; what each objective needs is checked here,
// against the props and obstacles the file names.
#include "objectives.h"

#include <algorithm>

#include "rcvsim/core/quote.h"
#include "rcvsim/core/suggest.h"
#include "rcvsim/core/units.h"

namespace rcvsim::scenario_reading {

namespace {

const std::initializer_list<std::pair<const char*, ObjectiveKind>> kObjectiveKinds = {
    {"reach_zone", ObjectiveKind::ReachZone},
    {"tow_into_zone", ObjectiveKind::TowIntoZone},
    {"carry_into_zone", ObjectiveKind::CarryIntoZone},
    {"break_through", ObjectiveKind::BreakThrough},
    {"stop_in_zone", ObjectiveKind::StopInZone},
    {"keep_in_lane", ObjectiveKind::KeepInLane},
    {"repeat_lane", ObjectiveKind::RepeatLane},
    {"max_speed", ObjectiveKind::MaxSpeed},
    {"avoid_hit", ObjectiveKind::AvoidHit},
    {"avoid_zone", ObjectiveKind::AvoidZone}};

// what each kind takes
struct KindNeeds {
  bool zone, target, speed, hold, lane;
};

KindNeeds needsOf(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::ReachZone:
    case ObjectiveKind::AvoidZone:
      return {true, false, false, false, false};
    case ObjectiveKind::TowIntoZone:
    case ObjectiveKind::CarryIntoZone:
      return {true, true, false, false, false};
    case ObjectiveKind::BreakThrough:
      return {false, true, false, false, false};
    case ObjectiveKind::StopInZone:
      return {true, false, false, true, false};
    case ObjectiveKind::KeepInLane:
    case ObjectiveKind::RepeatLane:
      return {false, false, false, false, true};
    case ObjectiveKind::MaxSpeed:
      return {false, false, true, false, false};
    case ObjectiveKind::AvoidHit:
      return {false, false, false, false, false};
  }
  return {};
}

// a key only some kinds take: whether `kind` needs it, or allows it without needing it
struct KeyRule {
  const char* key;
  bool needed, allowed;
};

std::vector<KeyRule> keyRules(ObjectiveKind kind) {
  const KindNeeds needs = needsOf(kind);
  const bool lane = kind == ObjectiveKind::KeepInLane || kind == ObjectiveKind::RepeatLane;
  const bool repeat = kind == ObjectiveKind::RepeatLane;
  const bool speed = kind == ObjectiveKind::MaxSpeed;
  const bool avoid = kind == ObjectiveKind::AvoidHit;
  return {{"zone", needs.zone, speed},    {"target", needs.target, false},
          {"speed", needs.speed, false},  {"hold_s", needs.hold, false},
          {"lane", needs.lane, false},    {"grace_s", false, lane},
          {"repetitions", false, repeat}, {"out_and_back", false, repeat},
          {"applies", false, speed},      {"avoid", false, avoid},
          {"avoid_tag", false, avoid}};
}

Region readLane(Reader& l) {
  Region lane;
  lane.shape = Region::Shape::Lane;
  lane.width = 3.0;
  if (!l.schema()) l.require("points");
  l.points("points", lane.points, -kWorld, kWorld, 2);
  l.number("width", lane.width, 0.5, 100.0);
  return lane;
}

struct Names {
  std::vector<std::string> props, obstacles, objectives;
};

// a prop or obstacle name an avoid_hit lists, or a did-you-mean
void checkAvoided(Reader& t, const std::string& name, const Names& names) {
  const bool known = std::count(names.props.begin(), names.props.end(), name) ||
                     std::count(names.obstacles.begin(), names.obstacles.end(), name);
  if (known) return;
  std::vector<std::string> all = names.props;
  all.insert(all.end(), names.obstacles.begin(), names.obstacles.end());
  t.fail("avoid", "no prop or obstacle named " + quote(name) + didYouMean(name, all));
}

void checkTarget(Reader& t, const Objective& o, const Scenario& s, const Names& names) {
  const PropDef* prop = s.findProp(o.target);
  if (!prop)
    t.fail("target", "no prop named " + quote(o.target) + didYouMean(o.target, names.props));
  else if (o.kind == ObjectiveKind::TowIntoZone && !prop->towable)
    t.fail("target", "prop " + quote(o.target) + " is not towable (give it `towable = {}`)");
  else if (o.kind == ObjectiveKind::CarryIntoZone && !prop->carryable)
    t.fail("target", "prop " + quote(o.target) + " is not carryable (give it `carryable = true`)");
  else if (o.kind == ObjectiveKind::BreakThrough && !prop->breakable)
    t.fail("target", "prop " + quote(o.target) + " is not breakable (give it `breakable = {...}`)");
}

// every key a kind does not take is an error; every key it needs must be there
void checkKeys(Reader& t, const Objective& o) {
  const std::string kind = objectiveKindName(o.kind);
  for (const KeyRule& rule : keyRules(o.kind)) {
    if (rule.needed) {
      t.require(rule.key);
    } else if (!rule.allowed && t.has(rule.key)) {
      t.fail(rule.key, "not used by " + kind);
    }
  }
  const bool speed_zone = o.kind == ObjectiveKind::MaxSpeed;
  if (speed_zone && (o.applies == SpeedApplies::InZone) != o.zone.has_value())
    t.fail(o.zone ? "zone" : "applies",
           "a speed limit with a zone applies \"in_zone\", and one that applies \"in_zone\" "
           "needs a zone");
}

void readObjective(Reader& t, Scenario& s, const Names& names) {
  Objective o;
  t.require("kind");
  const auto unset = static_cast<ObjectiveKind>(-1);
  o.kind = unset;
  t.choice("kind", o.kind, kObjectiveKinds);
  const bool has_kind = o.kind != unset;  // present and valid
  if (!has_kind) o.kind = ObjectiveKind::ReachZone;
  t.string("name", o.name);
  t.string("description", o.description);
  t.table("zone", [&](Reader& z) { o.zone = readZone(z); });
  t.table("lane", [&](Reader& l) { o.zone = readLane(l); });
  t.string("target", o.target);
  t.strings("avoid", o.avoid);
  t.string("avoid_tag", o.avoid_tag);
  t.number("speed", o.speed_mps, 0.1, 30.0);
  t.choice("applies", o.applies,
           {{"always", SpeedApplies::Always},
            {"in_zone", SpeedApplies::InZone},
            {"carrying", SpeedApplies::Carrying},
            {"towing", SpeedApplies::Towing}});
  t.number("hold_s", o.hold_s, 0.5, 600.0);
  t.number("grace_s", o.grace_s, 0.0, 60.0);
  t.integer("repetitions", o.repetitions, 1, 100);
  t.boolean("out_and_back", o.out_and_back);
  t.string("after", o.after);
  t.boolean("optional", o.optional);
  if (!t.schema() && has_kind) {
    checkKeys(t, o);
    if (!o.target.empty()) checkTarget(t, o, s, names);
    for (const std::string& avoided : o.avoid) checkAvoided(t, avoided, names);
    if (!o.name.empty() && std::count(names.objectives.begin(), names.objectives.end(), o.name))
      t.fail("name", "duplicate objective name " + quote(o.name));
    if (!o.after.empty() && !std::count(names.objectives.begin(), names.objectives.end(), o.after))
      t.fail("after", "no earlier objective named " + quote(o.after) +
                          didYouMean(o.after, names.objectives));
  }
  s.sim.objectives.push_back(o);
}

}  // namespace

// zone = {x, y, radius} | {x, y, length, width, yaw_deg} | {points = [[x, y], ...]}
Region readZone(Reader& z) {
  Region region;
  if (z.has("points")) {
    region.shape = Region::Shape::Polygon;
    z.points("points", region.points, -kWorld, kWorld, 3);
    for (const char* key : {"x", "y", "radius", "length", "width", "yaw_deg"})
      if (z.has(key))
        z.fail(key, "a zone with `points` is a polygon: it takes no " + std::string(key));
    return region;
  }
  if (!z.schema()) {
    z.require("x");
    z.require("y");
  }
  z.number("x", region.centre.x(), -kWorld, kWorld);
  z.number("y", region.centre.y(), -kWorld, kWorld);
  const bool rectangle = z.has("length") || z.has("width");
  z.number("radius", region.radius, 0.5, 500.0);
  z.number("length", region.length, 0.5, 1000.0);
  z.number("width", region.width, 0.5, 1000.0);
  z.number("yaw_deg", region.yaw_deg, -360.0, 360.0);
  if (z.schema()) {
    z.points("points", region.points, -kWorld, kWorld, 3);
    return region;
  }
  if (rectangle) {
    region.shape = Region::Shape::Rectangle;
    z.require("length");
    z.require("width");
    if (z.has("radius")) z.fail("radius", "a zone with `length` and `width` is a rectangle");
  } else if (z.has("yaw_deg")) {
    z.fail("yaw_deg", "only a rectangle (with `length` and `width`) is turned");
  }
  return region;
}

// lane = {points = [[x, y], ...], width = 3}
void readObjectives(Reader& root, Scenario& s) {
  Names names;
  for (const PropDef& p : s.sim.props) names.props.push_back(p.name);
  for (const ObstacleDef& o : s.sim.world.obstacles)
    if (!o.name.empty()) names.obstacles.push_back(o.name);
  root.tables("objectives", [&](Reader& t, size_t) {
    s.locations.objectives.push_back(t.where());
    readObjective(t, s, names);
    // `after` names an earlier objective, so a sequence reads top to bottom
    names.objectives.push_back(s.sim.objectives.back().name);
  });
}

const char* objectiveKindNameOf(ObjectiveKind kind) {
  for (const auto& [name, value] : kObjectiveKinds)
    if (value == kind) return name;
  return "?";
}

}  // namespace rcvsim::scenario_reading

namespace rcvsim {

const char* objectiveKindName(ObjectiveKind kind) {
  return scenario_reading::objectiveKindNameOf(kind);
}

std::vector<std::string> objectiveKeys(ObjectiveKind kind) {
  std::vector<std::string> keys = {"kind", "name", "description"};
  for (const scenario_reading::KeyRule& rule : scenario_reading::keyRules(kind))
    if (rule.needed || rule.allowed) keys.push_back(rule.key);
  keys.insert(keys.end(), {"after", "optional"});
  return keys;
}

std::vector<std::string> objectiveKindNames() {
  std::vector<std::string> names;
  for (const auto& [name, kind] : scenario_reading::kObjectiveKinds) names.push_back(name);
  return names;
}

std::string describeObjective(const Objective& o) {
  if (!o.description.empty()) return o.description;
  switch (o.kind) {
    case ObjectiveKind::ReachZone:
      return "reach the zone";
    case ObjectiveKind::TowIntoZone:
      return "tow " + o.target + " into the zone";
    case ObjectiveKind::CarryIntoZone:
      return "carry " + o.target + " into the zone";
    case ObjectiveKind::BreakThrough:
      return "break through " + o.target;
    case ObjectiveKind::StopInZone:
      return "stop in the zone for " + std::to_string(int(o.hold_s)) + " s";
    case ObjectiveKind::KeepInLane:
      return "keep to the lane";
    case ObjectiveKind::RepeatLane:
      return o.out_and_back ? "drive the lane to its end and back" : "drive the lane to its end";
    case ObjectiveKind::MaxSpeed:
      return "stay below " + kmhText(o.speed_mps);
    case ObjectiveKind::AvoidHit:
      return o.avoid.empty() && o.avoid_tag.empty() ? "touch no prop" : "do not hit them";
    case ObjectiveKind::AvoidZone:
      return "keep out of the zone";
  }
  return "objective";
}

}  // namespace rcvsim
