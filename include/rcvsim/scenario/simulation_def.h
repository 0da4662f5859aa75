// What a run is made of: world, vehicle and tools, props, objectives. Scenario files fill it;
// the simulation runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/event.h"
#include "rcvsim/core/link.h"
#include "rcvsim/core/math.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "rcvsim/world/region.h"
#include "rcvsim/world/surface.h"
#include "rcvsim/world/world_def.h"

namespace rcvsim {

/// What a prop is; each kind has a default mesh, size and mass.
enum class PropKind { Wall, Crate, Barrel, Rock, Tree, Car, Stretcher, Post };

/// A prop that breaks when hit hard enough.
struct Breakable {
  Material material = Material::Wood;  ///< what it is made of
  double threshold_j = 1500.0;         ///< impact energy that breaks it (J)
};

/// A prop the vehicle can tow with a line from its tow eye.
struct Towable {
  Vec3 anchor = Vec3::Zero();  ///< where the tow line attaches, in the prop's frame (m)
};

/// A loose or fixed object placed in the world.
struct PropDef {
  std::string name;                    ///< unique within the scenario; objectives refer to it
  PropKind kind = PropKind::Crate;     ///< what it is
  std::string mesh;                    ///< resolved path of its glTF model; empty: drawn as a box
  Pose pose;                           ///< footprint centre (z: height above the ground), yaw
  Vec3 size = {1.0, 1.0, 1.0};         ///< extent along its local x, y, z (m)
  double mass_kg = 0.0;                ///< mass (kg); 0 means fixed in place
  std::optional<Breakable> breakable;  ///< set when it can be broken
  std::optional<Towable> towable;      ///< set when it can be towed
  bool carryable = false;              ///< whether the vehicle can carry it on its rear deck
  std::vector<std::string> tags;       ///< words objectives and criteria pick props by
};

/// What an objective asks of the operator.
enum class ObjectiveKind {
  ReachZone,      ///< the chassis enters the zone
  TowIntoZone,    ///< the target, on the tow rope, is in the zone
  CarryIntoZone,  ///< the target, carried (on the deck or set down after), is in the zone
  BreakThrough,   ///< the target is broken
  StopInZone,     ///< the vehicle stands still in the zone for `hold_s`
  KeepInLane,     ///< from entering the lane to reaching its end, the chassis keeps inside it
  RepeatLane,     ///< `repetitions` clean runs down the lane (and back): a test lane's score
  MaxSpeed,       ///< limit: the ground speed never passes `speed_mps` (where `applies`)
  AvoidHit,       ///< limit: the vehicle touches none of the named props and obstacles
  AvoidZone,      ///< limit: the chassis never enters the zone (a no-go zone)
};

/// Where a speed limit applies.
enum class SpeedApplies { Always, InZone, Carrying, Towing };

/// Dust thrown up by the tracks.
struct DustSettings {
  bool enabled = true;   ///< whether dust is drawn
  double density = 1.0;  ///< relative amount of dust (1 = normal)
};

/// One thing to achieve (or to avoid) within the time limit.
struct Objective {
  ObjectiveKind kind = ObjectiveKind::ReachZone;  ///< what is asked
  std::string name;            ///< how other objectives (`after`) and reports name it; may be empty
  std::string description;     ///< what the trainee is told; empty: generated from the kind
  std::optional<Region> zone;  ///< where: the goal's zone, a no-go zone, a lane, a limit's area
  std::string target;          ///< tow/carry/break_through: the prop (by name)
  std::vector<std::string> avoid;  ///< avoid_hit: props and named obstacles; empty: every prop
  std::string avoid_tag;           ///< avoid_hit: every prop and obstacle with this tag
  double speed_mps = 0.0;          ///< max_speed: the speed not to exceed (m/s)
  SpeedApplies applies = SpeedApplies::Always;  ///< max_speed: where or when it applies
  double hold_s = 0.0;                          ///< stop_in_zone: how long to stand still there (s)
  double grace_s = 1.0;      ///< keep_in_lane, repeat_lane: how long the chassis may be outside (s)
  int repetitions = 5;       ///< repeat_lane: clean repetitions asked for
  bool out_and_back = true;  ///< repeat_lane: a repetition returns to the lane's start
  std::string after;         ///< counts only once the objective of this name is met
  bool optional = false;     ///< met or not, it does not decide the run's result
};

/// Limits past which a body counts as unstable and is reset or removed.
struct StabilityLimits {
  double max_linear_speed = 60.0;    ///< m/s; nothing in these worlds moves this fast
  double max_angular_speed = 150.0;  ///< rad/s
  double safe_pose_interval = 0.5;   ///< how often a stable vehicle pose is kept (s)
  double max_below_ground = 0.5;     ///< the chassis this far under the terrain is lost (m)
  int storm_resets = 5;              ///< this many resets ...
  double storm_window = 10.0;        ///< ... within this long (s) abort the run
};

/// Everything needed to build a simulation; the same def and control stream give the same run.
struct SimulationDef {
  WorldDef world;                      ///< terrain, obstacles, debris
  TrackedVehicleSettings vehicle;      ///< the rig
  Pose spawn;                          ///< vehicle pose at start (z is lifted onto the ground)
  double step_hz = 240.0;              ///< fixed physics rate (steps per second)
  uint64_t seed = 1;                   ///< seed for everything random in the run
  StabilityLimits stability;           ///< stability guard thresholds
  std::vector<PropDef> props;          ///< placed objects
  FittedTools tools;                   ///< tools fitted to the vehicle
  std::vector<Objective> objectives;   ///< what the run asks of the operator
  std::vector<SurfaceLayer> surfaces;  ///< ground surfaces; later layers lie over earlier ones
  DustSettings dust;                   ///< track dust
  Vec3 wind = {0.4, 0.15, 0.0};        ///< wind (m/s, the way it blows): dust drifts, plants sway
  double time_limit_s = 0.0;           ///< the run ends in a time-out after this (s); 0: none
  LinkSettings link;                   ///< the radio link (off: a perfect one)
  std::vector<LinkFault> faults;       ///< planned faults on the link, by start time
};

}  // namespace rcvsim
