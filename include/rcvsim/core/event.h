// Typed events of a simulation step: a kind, the time, the place and the ids involved. Views,
// sound and assessment read the fields; text for people is made from them when printed.
#pragma once

#include <cstdint>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/ids.h"
#include "rcvsim/core/link.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/shape.h"

namespace rcvsim {

/// What happened.
enum class EventKind : uint8_t {
  StabilityReset,    ///< a vehicle body went non-finite or absurdly fast; it was reset
  BodyRemoved,       ///< a non-vehicle body went unstable and was taken out of the world
  GearChanged,       ///< the operator changed gear (gear)
  HandbrakeChanged,  ///< the handbrake was set or released (engaged)
  Impact,            ///< the vehicle hit something hard (part, hit, prop/obstacle/plant, impulse)
  Break,             ///< a prop broke into fragments (prop, material, part, energy)
  FragmentsExpired,  ///< a broken prop's fragments reached their lifetime and went (prop)
  Attach,            ///< a tow rope was tied or a load picked up (prop, hold)
  Release,           ///< a tow rope was untied or a load set down (prop, hold)
  RopeTaut,          ///< the tow rope went taut (prop)
  ObjectiveDone,     ///< an objective was met (objective)
  ObjectiveFailed,   ///< an objective was failed (objective)
  RunFinished,       ///< the run ended (result)
  ActionRefused,     ///< tow or carry pressed with nothing to do it on (hold, refusal)
  VehicleReset,      ///< the operator put the vehicle back to its last safe pose
  LinkLost,          ///< the radio link went down: out of range, shadowed or dropped (margin)
  LinkRestored,      ///< the radio link came back (margin)
  FailsafeStop,      ///< commands were silent for the control timeout: the vehicle was stopped
  LinkFaultStarted,  ///< a fault on the link began, planned or triggered (fault)
};

/// Why a tow or carry press did nothing.
enum class Refusal : uint8_t { None, NothingInReach, NoRoomToSetDown };

/// The part of the vehicle a contact went through.
enum class VehiclePart : uint8_t { None, Hull, Guard, Spike, Shield, Wheel };

/// What a breakable prop is made of; each material has its own break threshold and sound.
enum class Material : uint8_t { Glass, Wood, Brick, Concrete };

/// How the vehicle holds a prop.
enum class Hold : uint8_t { None, TowRope, Deck };

/// How the run stands.
enum class RunState : uint8_t {
  Running,
  Success,
  Failure,
  TimeOut,
  Aborted,  ///< the vehicle could not be kept stable: resets came too fast, or no safe place
};

/// One event, stamped with the simulation time it happened at. Each kind sets the fields its
/// comment names; the others keep their defaults.
struct Event {
  Event() = default;
  /// An event of `kind` at `time` and `position`, every other field at its default.
  explicit Event(EventKind kind, double time = 0.0, const Vec3& position = Vec3::Zero())
      : kind(kind), time(time), position(position) {}

  EventKind kind = EventKind::Impact;  ///< what happened
  double time = 0.0;                   ///< simulation time (s)
  Vec3 position = Vec3::Zero();        ///< where, when it has a place

  VehiclePart part = VehiclePart::None;  ///< the vehicle's part in an impact or a break
  BodyRole hit = BodyRole::Terrain;      ///< impact, body removed: the kind of body involved
  PropId prop;                           ///< the prop involved
  ObstacleId obstacle;                   ///< impact: the obstacle hit
  PlantId plant;                         ///< impact: the tree or rock hit
  ObjectiveId objective;                 ///< objective events: which
  BodyId body;                           ///< body removed: which
  Material material = Material::Wood;    ///< break: what broke
  Hold hold = Hold::None;                ///< attach, release: rope or deck
  Gear gear = Gear::Normal;              ///< gear changed: the new gear
  bool engaged = false;                  ///< handbrake changed: set (true) or released
  RunState result = RunState::Running;   ///< run finished: how
  Refusal refusal = Refusal::None;       ///< action refused: why
  double impulse = 0.0;                  ///< impact: normal impulse of the contact (N s)
  double energy = 0.0;                   ///< break: energy the impulses took out (J)
  double safe_time = 0.0;                ///< stability reset: when the restored pose was taken (s)
  double margin_db = 0.0;                ///< link lost, restored: the signal margin then (dB)
  LinkFault fault;                       ///< link fault started: the fault
};

/// Short lower-case name of an event kind, for logs and JSON ("impact").
const char* eventKindName(EventKind kind);
/// Name of a material as scenario files write it ("glass").
const char* materialName(Material material);
/// Name of a vehicle part ("spike").
const char* vehiclePartName(VehiclePart part);
/// Name of a body role ("obstacle").
const char* bodyRoleName(BodyRole role);
/// Name of a run state as reports write it ("success", "time-out").
const char* runStateName(RunState state);

}  // namespace rcvsim
