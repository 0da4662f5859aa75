// What the editor's panels show: the scene's lists, the selected table's form, and the outlines
// and handles of what is on the ground, projected into the picture.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app_paths.h"
#include "editor_session.h"
#include "rcvsim/scenario/criteria.h"
#include "training_records.h"
#include "training_session.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// a round outline's corners
constexpr int kRingSegments = 32;
// outlines float this far above the ground so the ground never hides them (m)
constexpr double kLift = 0.05;
// the turn handle stands this far beyond the footprint's front (m)
constexpr double kTurnReach = 1.0;

// the outline colours by kind: the vehicle's green, props white, obstacles grey, rubble brown,
// objective zones yellow, surfaces blue, the station magenta (RGBA, red in the lowest byte)
uint32_t colourOf(EntityKind kind) {
  switch (kind) {
    case EntityKind::Spawn:
      return 0xff50d050u;
    case EntityKind::Prop:
      return 0xfff0f0f0u;
    case EntityKind::Obstacle:
      return 0xffb0b0b0u;
    case EntityKind::Debris:
      return 0xff3070a0u;
    case EntityKind::ObjectiveZone:
      return 0xff30d0ffu;
    case EntityKind::SurfaceZone:
      return 0xffffa050u;
    case EntityKind::LinkStation:
      return 0xffff50ffu;
  }
  return 0xffffffffu;
}

// a footprint's ring on the ground, in world points
std::vector<GroundPoint> ringOf(const EntityShape& e) {
  std::vector<GroundPoint> ring;
  if (e.round) {
    for (int i = 0; i < kRingSegments; ++i) {
      const double a = 2 * M_PI * i / kRingSegments;
      ring.push_back(e.centre + 0.5 * e.extent.x() * GroundPoint(std::cos(a), std::sin(a)));
    }
    return ring;
  }
  for (const auto& [u, v] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
    ring.push_back(outOfFootprint(e, GroundPoint(0.5 * u * e.extent.x(), 0.5 * v * e.extent.y())));
  return ring;
}

}  // namespace

std::string selectionOf(const EntityShape& shape) {
  const size_t zone = shape.table.rfind(".zone");
  return zone == std::string::npos ? shape.table : shape.table.substr(0, zone);
}

std::optional<EntityShape> EditorSession::selectedShape() const {
  if (dragged_) return dragged_;
  for (const EntityShape& e : model_.entities())
    if (selectionOf(e) == selected_) return e;
  return std::nullopt;
}

std::optional<ScreenPoint> EditorSession::screenPointOf(GroundPoint p) const {
  const double z = preview_->terrain().heightAt(p.x(), p.y()) + kLift;
  return projectToScreen(camera_.pose(), options_.width, options_.height, Vec3(p.x(), p.y(), z));
}

std::vector<EditorOutline> EditorSession::outlines() const {
  std::vector<EditorOutline> out;
  const std::optional<EntityShape> selected = selectedShape();
  for (EntityShape e : model_.entities()) {
    const bool is_selected = selected && selected->id == e.id;
    if (is_selected) e = *selected;  // as a drag has it so far
    EditorOutline o;
    o.colour = colourOf(e.id.kind);
    o.selected = is_selected;
    o.label = e.label;
    for (const GroundPoint& p : ringOf(e)) {
      const std::optional<ScreenPoint> s = screenPointOf(p);
      if (!s) {
        o.points.clear();
        break;
      }
      o.points.insert(o.points.end(), {s->x, s->y});
    }
    if (is_selected && !o.points.empty()) {
      const GroundPoint front(0.5 * e.extent.x() + kTurnReach, 0);
      if (e.turns)
        if (auto s = screenPointOf(outOfFootprint(e, front))) o.turn_x = s->x, o.turn_y = s->y;
      if (e.resizes)
        if (auto s = screenPointOf(e.round ? e.centre + 0.5 * e.extent.x() * GroundPoint(0, 1)
                                           : ringOf(e)[0]))
          o.scale_x = s->x, o.scale_y = s->y;
    }
    out.push_back(std::move(o));
  }
  return out;
}

namespace {

// the tables without a place on the ground, for the scene's second list
std::vector<EditorEntry> tablesOf(const Scenario& s) {
  std::vector<EditorEntry> tables = {{"scenario: name, briefing, time limit", ""}};
  for (const char* table :
       {"environment", "terrain", "vehicle", "tools", "dust", "cameras", "link"})
    tables.push_back({table, table});
  for (size_t i = 0; i < s.sim.objectives.size(); ++i) {
    const Objective& o = s.sim.objectives[i];
    tables.push_back({"objective " + std::to_string(i + 1) + ": " + objectiveKindName(o.kind),
                      entryPath("objectives", i)});
  }
  for (size_t i = 0; i < s.criteria.size(); ++i)
    tables.push_back(
        {"criterion " + std::to_string(i + 1) + ": " + metricName(s.criteria[i].metric),
         entryPath("criteria", i)});
  for (size_t i = 0; i < s.sim.surfaces.size(); ++i)
    tables.push_back({"surface " + s.sim.surfaces[i].name, entryPath("surfaces", i)});
  for (size_t i = 0; i < s.sim.faults.size(); ++i)
    tables.push_back({"link fault " + std::to_string(i + 1), entryPath("faults", i)});
  return tables;
}

}  // namespace

EditorCatalogue editorCatalogue(const AppPaths& paths, std::vector<std::string>& sources) {
  EditorCatalogue c;
  c.props = propKindNames();
  c.obstacles = obstacleKindNames();
  for (int g = 0; g <= int(GroundKind::Asphalt); ++g)
    c.grounds.push_back(groundKindName(static_cast<GroundKind>(g)));
  c.objectives = objectiveKindNames();
  for (size_t k = 0; k < c.objectives.size(); ++k) {
    const std::vector<std::string> keys = objectiveKeys(static_cast<ObjectiveKind>(k));
    auto takes = [&](const char* key) { return std::count(keys.begin(), keys.end(), key) > 0; };
    // a speed limit may have a zone, but it is a limit first: it is added, not placed
    if (takes("lane") || (takes("zone") && !takes("speed"))) c.zoned.push_back(c.objectives[k]);
  }
  for (const auto& [name, metric] : metricNames()) c.metrics.push_back(name);
  c.templates.push_back("empty yard");
  sources = {""};
  for (const std::string& file : tomlFilesIn(paths.scenarios + "/proving_ground")) {
    c.templates.push_back("lane: " + fs::path(file).stem().string());
    sources.push_back(file);
  }
  for (const std::string& file : tomlFilesIn(paths.scenarios)) {
    c.templates.push_back("copy of " + fs::path(file).stem().string());
    sources.push_back(file);
  }
  return c;
}

// the selected table's keys and values; read again only when the text or the selection changes,
// not every frame (each value is found by reading the file's text)
const std::vector<EditorField>& EditorSession::formFields() const {
  if (form_.revision == model_.revision() && form_.table == selected_) return form_.fields;
  form_ = {model_.revision(), selected_, {}};
  if (selected_ != "-")
    for (const std::string& key : model_.keysOf(selected_))
      form_.fields.push_back({key, model_.valueOf(keyPath(selected_, key)).value_or("")});
  return form_.fields;
}

EditorView EditorSession::view() const {
  EditorView v;
  v.file = model_.path();
  v.dirty = model_.dirty();
  v.undo = model_.undoName();
  v.redo = model_.redoName();
  const Scenario& s = model_.scenario();
  for (const EntityShape& e : model_.entities()) v.entities.push_back({e.label, selectionOf(e)});
  v.tables = tablesOf(s);
  v.selected = selected_;
  v.fields = formFields();
  v.editing = naming_new_ ? "" : editing_;
  v.typed = typed_;
  v.typed_whole = typed_whole_;
  if (naming_new_)
    v.typing_title =
        "The new scenario's file name, beside " + fs::path(model_.path()).filename().string();
  v.errors = errors_;
  v.message = !placing_.empty() ? "click the ground to place the " + placing_ + " (Escape: none)"
                                : message_;
  v.outlines = outlines();
  v.targets = {{"tow_into_zone", {}, "no towable prop yet: give one a towable.anchor"},
               {"carry_into_zone", {}, "no carryable prop yet: set one's carryable to true"},
               {"break_through", {}, "no breakable prop yet: give one a breakable.material"}};
  for (const PropDef& p : s.sim.props) {
    if (p.towable) v.targets[0].props.push_back(p.name);
    if (p.carryable) v.targets[1].props.push_back(p.name);
    if (p.breakable) v.targets[2].props.push_back(p.name);
  }
  v.catalogue = catalogue_;
  v.snap = snap_;
  v.snap_ground = snap_ground_;
  v.grid_m = grid_m_;
  v.top_down = camera_.top_down;
  v.can_record_expert = drive_succeeded_ && drive_text_ == model_.text();
  v.drive = drive_result_;
  return v;
}

}  // namespace rcvsim
