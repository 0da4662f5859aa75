// The scenario editor's model: a scenario file's text, what it places on the ground, and every
// edit an instructor makes, with undo and redo. Each edit is written into the text as a person
// would (rcvsim/editor/toml_text.h) and read back by the scenario loader: an edit the loader
// refuses is not made, and its messages are the loader's own (no second validator). No window
// and no GL: the app draws it, the tests drive it directly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"
#include "rcvsim/editor/toml_text.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {

/// What the editor places and shapes on the ground.
enum class EntityKind : uint8_t {
  Spawn,          ///< where the vehicle starts
  Prop,           ///< a [[props]] entry
  Obstacle,       ///< an [[obstacles]] entry
  Debris,         ///< a [[debris]] disc
  ObjectiveZone,  ///< an objective's zone (circle or rectangle)
  SurfaceZone,    ///< a surface's zone
  LinkStation,    ///< the radio link's antenna
};

/// One thing on the ground: its kind and its entry's index among its kind's entries.
struct EntityId {
  EntityKind kind = EntityKind::Spawn;  ///< what it is
  size_t index = 0;  ///< props[index], objectives[index], ...; 0 for the spawn and the station
  bool operator==(const EntityId&) const = default;
};

/// How an entity lies on the ground, for drawing it, picking it and its handles.
struct EntityShape {
  EntityId id;               ///< which one
  std::string table;         ///< its table's key path: "spawn", "props[2]", "objectives[0].zone"
  std::string label;         ///< "prop disabled_car (car)"
  GroundPoint centre{0, 0};  ///< footprint centre (m)
  double yaw_deg = 0.0;      ///< heading, counter-clockwise from east
  GroundPoint extent{1, 1};  ///< footprint length along its heading and width (m); round: diameter
  double height = 0.0;       ///< how tall it stands (m)
  bool round = false;        ///< a circle: zones, rubble discs, the station
  bool turns = false;        ///< has a heading to turn
  bool resizes = false;      ///< has a size or radius to scale
};

/// One change to the text: set a key path to a TOML value, or remove it (no value).
struct KeyChange {
  std::string path;                    ///< "props[2].x"
  std::optional<std::string> literal;  ///< as TOML writes it; none removes the key
};

/// The templates a new scenario starts from.
enum class ScenarioTemplate : uint8_t {
  EmptyYard,  ///< flat ground, the vehicle and one zone to reach
  Copy,       ///< a copy of a scenario file (a shipped one, or a proving-ground lane)
};

/// A new scenario's text from a template; `source` is the file a Copy copies. The files the
/// source names beside itself (a heightmap, a model) are copied beside `destination` under the
/// same names, as the loader looks for them there; one in the way is an error.
Result<std::string> scenarioFromTemplate(ScenarioTemplate kind, const std::string& source,
                                         const std::string& destination);

/// A scenario being edited.
class EditorModel {
 public:
  /// Opens a scenario file; one the loader refuses is not opened (its errors are returned).
  static Result<EditorModel> open(const std::string& path, const std::string& assets_dir);
  /// A new scenario with this text, to be saved at `path` (it must load).
  static Result<EditorModel> create(const std::string& path, std::string text,
                                    const std::string& assets_dir);

  /// The text as edited.
  const std::string& text() const { return text_; }
  /// Where it is saved.
  const std::string& path() const { return path_; }
  /// The scenario the text reads as now.
  const Scenario& scenario() const { return scenario_; }
  /// Whether there are edits not saved.
  bool dirty() const { return text_ != saved_text_; }
  /// Counts every accepted edit, undo and redo: a view rebuilt at one count is current.
  uint64_t revision() const { return revision_; }

  /// Every entity on the ground, spawn first.
  std::vector<EntityShape> entities() const;
  /// The entity's shape; none when it is gone.
  std::optional<EntityShape> shapeOf(EntityId id) const;
  /// The smallest entity whose footprint holds `point` (within `slack` metres); none else.
  std::optional<EntityId> pick(GroundPoint point, double slack = 0.3) const;

  /// Applies changes as one edit (one undo step) named `what`; when the loader refuses the
  /// result, nothing changes and its errors are returned.
  Status edit(const std::string& what, const std::vector<KeyChange>& changes);
  /// Moves an entity's footprint centre to `at`; `onto_ground` also sets a lifted prop (one
  /// with a `z`, stacked on another) down on the ground.
  Status move(EntityId id, GroundPoint at, bool onto_ground = false);
  /// Turns an entity to `yaw_deg`.
  Status turn(EntityId id, double yaw_deg);
  /// Sets a footprint's length and width (a round one's diameter is extent.x), keeping height.
  Status resize(EntityId id, GroundPoint extent);
  /// Adds a prop of `kind` ("barrel") at `at`, named after its kind; returns it.
  Result<EntityId> addProp(const std::string& kind, GroundPoint at);
  /// Adds an obstacle of `kind` ("ramp") at `at`, of a size a trainee can drive.
  Result<EntityId> addObstacle(const std::string& kind, GroundPoint at);
  /// Adds a rubble disc at `at`.
  Result<EntityId> addDebris(GroundPoint at);
  /// Adds a surface of `ground` ("gravel") in a zone at `at`.
  Result<EntityId> addSurface(const std::string& ground, GroundPoint at);
  /// Adds an objective of `kind` ("reach_zone"); a kind with a zone gets one at `at`, a lane
  /// one eastward from it; `target` names its prop where the kind takes one.
  Result<size_t> addObjective(const std::string& kind, GroundPoint at,
                              const std::string& target = "");
  /// Adds a criterion on `metric` ("time_s").
  Result<size_t> addCriterion(const std::string& metric);
  /// Removes an entity (an objective's zone removes the objective, a surface's its surface).
  Status remove(EntityId id);
  /// Removes an entry of an array of tables ("objectives", 2).
  Status removeEntry(const std::string& array, size_t index);

  /// The keys the loader reads in a table ("props[2]", "objectives[0]", "environment", ""),
  /// sub-tables' keys dotted ("breakable.material"); an objective's, those of its kind only.
  std::vector<std::string> keysOf(const std::string& table) const;
  /// A key's value as written; none when it is not written (the loader's default holds).
  std::optional<std::string> valueOf(const std::string& path) const;

  /// Whether there is an edit to undo or redo.
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  /// What the next undo or redo would take back or make again ("move props[2]").
  std::string undoName() const { return undo_.empty() ? "" : undo_.back().what; }
  std::string redoName() const { return redo_.empty() ? "" : redo_.back().what; }
  /// Takes the last edit back; false when there is none.
  bool undo();
  /// Makes the last undone edit again; false when there is none.
  bool redo();

  /// Writes the text to its file through a temporary file and a rename: the file is whole, old
  /// or new, whatever happens.
  Status save();
  /// Saves at another path from now on.
  Status saveAs(const std::string& path);

 private:
  struct Step {
    std::string what;
    std::string text;
  };
  EditorModel() = default;
  Result<Scenario> read(const std::string& text) const;
  Status commit(const std::string& what, std::string text);
  bool travel(std::vector<Step>& from, std::vector<Step>& to);
  Status append(const std::string& what, const std::string& array,
                const std::vector<TomlKeyValue>& keys);
  Result<EntityId> added(EntityKind kind, size_t count_before, const Status& made);

  std::string path_;
  std::string assets_dir_;
  std::string text_;
  std::string saved_text_;
  Scenario scenario_;
  std::vector<Step> undo_;
  std::vector<Step> redo_;
  uint64_t revision_ = 0;
};

/// The nearest multiple of `grid` (m) in x and y; a grid of 0 leaves the point as it is.
GroundPoint snapToGrid(GroundPoint point, double grid);
/// A ground point in an entity's own frame: from its centre, x along its heading.
GroundPoint intoFootprint(const EntityShape& shape, GroundPoint world);
/// A point of an entity's own frame on the ground.
GroundPoint outOfFootprint(const EntityShape& shape, GroundPoint local);
/// The key path of an entry of an array of tables: "props[2]".
std::string entryPath(const std::string& array, size_t index);
/// The key path of a table's key: "props[2].x"; the top level's ("") is the key itself.
std::string keyPath(const std::string& table, const std::string& key);

}  // namespace rcvsim
