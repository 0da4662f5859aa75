// A training scenario: the world, the vehicle and its tools, the props and the objectives, read
// from a scenario file (TOML). See scenarios/REFERENCE.md for every key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"
#include "rcvsim/scenario/criteria.h"
#include "rcvsim/scenario/simulation_def.h"

namespace rcvsim {

/// Light and visibility.
struct EnvironmentSettings {
  double fog_density = 0.0;        ///< exponential fog coefficient (1/m); 0 = clear
  double time_of_day_h = 12.0;     ///< local solar time (hours, 0..24)
  double sun_azimuth_deg = 135.0;  ///< compass bearing of the sun (deg, clockwise from north)
};

/// The light of a scenario's time of day; the defaults are a high sun's.
struct Daylight {
  Vec3 sun_direction = Vec3::UnitZ();    ///< towards the sun (unit; north is +y, east +x)
  Vec3 sun_colour = {0.80, 0.76, 0.68};  ///< direct sunlight on a surface facing the sun
  Vec3 sky_colour = {0.56, 0.60, 0.68};  ///< skylight on a surface facing up
  Vec3 fog_colour = {0.72, 0.78, 0.84};  ///< haze at the horizon
};

/// The sun climbs from the horizon at 6 h to 60 degrees at noon and sets at 18 h (it never
/// drops below 5 degrees: the simulator has no night). Its light is whitest high up and turns
/// dimmer and redder towards the horizon, through more air; the sky and the haze follow.
Daylight daylightFor(const EnvironmentSettings& environment);

/// How the operator station starts.
struct CameraSetup {
  std::string active = "front";  ///< the vehicle camera shown large at start
  int resolution_divisor = 1;    ///< small windows render at 1/(5 N) of the window width
};

/// Where an entry of a scenario file is written, for problems found after it was read.
struct EntryLocation {
  int line = 0;    ///< 1-based; 0 when unknown
  int column = 0;  ///< 1-based; 0 when unknown
};

/// Where the scenario's entries are written, by their index in the SimulationDef.
struct ScenarioLocations {
  EntryLocation spawn;                    ///< the [spawn] table
  EntryLocation terrain;                  ///< the [terrain] table
  std::vector<EntryLocation> obstacles;   ///< each [[obstacles]] entry
  std::vector<EntryLocation> props;       ///< each [[props]] entry
  std::vector<EntryLocation> objectives;  ///< each [[objectives]] entry
  std::vector<EntryLocation> surfaces;    ///< each [[surfaces]] entry
  std::vector<EntryLocation> criteria;    ///< each [[criteria]] entry
  EntryLocation link;                     ///< the [link] table
  std::vector<EntryLocation> faults;      ///< each [[faults]] entry
};

/// A complete scenario, ready to build a Simulation from `sim`.
struct Scenario {
  std::string name;                    ///< shown to the trainee
  std::string description;             ///< briefing text
  std::string source_path;             ///< the file it was read from (or the source name)
  std::string source_text;             ///< the text it was parsed from (a recording keeps it)
  std::string base_dir;                ///< the folder its own files are looked for in
  SimulationDef sim;                   ///< world, vehicle, props, tools, objectives, seed
  std::vector<CriterionDef> criteria;  ///< what the run is assessed on; empty: the defaults
  std::string vehicle_path;            ///< resolved path of the vehicle file
  EnvironmentSettings environment;     ///< fog and sun
  CameraSetup cameras;                 ///< operator station at start
  ScenarioLocations locations;         ///< where each entry is written in the file
  Vec3 terrain_extent = Vec3::Zero();  ///< the terrain's width (x), depth (y) and relief (m)

  /// The prop with this name, or null.
  const PropDef* findProp(const std::string& prop_name) const;
};

/// Reads and checks a scenario file; every problem in it is reported, none is fatal alone.
/// Asset paths resolve against the file's folder first, then `assets_dir`.
Result<Scenario> loadScenario(const std::string& path, const std::string& assets_dir);
/// Gives problems found after loading, which name only a field ("surfaces", "props[2]"), the
/// scenario's file and, where the field is an entry of it, that entry's line and column.
void locateInScenario(std::vector<Error>& errors, const Scenario& scenario);
/// Parses scenario text; `source_name` appears in errors, `base_dir` is its folder.
Result<Scenario> parseScenario(const std::string& text, const std::string& source_name,
                               const std::string& base_dir, const std::string& assets_dir);
/// Every key path the loader reads, e.g. "props[].breakable.threshold", sorted.
std::vector<std::string> scenarioKeyPaths();
/// Every prop kind's name as written in scenario files, in the reference's order.
std::vector<std::string> propKindNames();
/// Every obstacle kind's name as written in scenario files ("step", "bar", "ramp", "block").
std::vector<std::string> obstacleKindNames();
/// Every objective kind's name as written in scenario files, in the reference's order.
std::vector<std::string> objectiveKindNames();
/// The keys an objective of `kind` takes: its kind's own and those every objective takes. The
/// loader refuses the others; the editor's form offers only these.
std::vector<std::string> objectiveKeys(ObjectiveKind kind);
/// Name of a prop kind as written in scenario files ("barrel").
const char* propKindName(PropKind kind);
/// What an objective asks, for the trainee: its description, or one made from its kind.
std::string describeObjective(const Objective& objective);
/// Name of an objective kind as written in scenario files ("reach_zone").
const char* objectiveKindName(ObjectiveKind kind);

}  // namespace rcvsim
