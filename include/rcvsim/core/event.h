// Typed events of a simulation step: the time, the place, who caused it and a payload of its
// own kind. Views, sound and assessment read the payloads; text for people is made from them
// when printed, and one table (eventKindInfo) names every kind for the HUD, the log and reports.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/ids.h"
#include "rcvsim/core/instructor.h"
#include "rcvsim/core/link.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/shape.h"

namespace rcvsim {

/// What happened; the order is that of EventData's alternatives.
enum class EventKind : uint8_t {
  StabilityReset,        ///< a vehicle body went non-finite or absurdly fast; it was reset
  BodyRemoved,           ///< a non-vehicle body went unstable and was taken out of the world
  GearChanged,           ///< the gear the vehicle gets changed
  HandbrakeChanged,      ///< the handbrake the vehicle gets was set or released
  Impact,                ///< the vehicle hit something hard
  Break,                 ///< a prop broke into fragments
  FragmentsExpired,      ///< a broken prop's fragments reached their lifetime and went
  Attach,                ///< a tow rope was tied or a load picked up
  Release,               ///< a tow rope was untied or a load set down
  RopeTaut,              ///< the tow rope went taut
  ObjectiveDone,         ///< an objective was met
  ObjectiveFailed,       ///< an objective was failed
  RunFinished,           ///< the run ended
  ActionRefused,         ///< tow or carry pressed with nothing to do it on
  VehicleReset,          ///< the vehicle was put back to its last safe pose on request
  LinkLost,              ///< the radio link went down: out of range, shadowed or dropped
  LinkRestored,          ///< the radio link came back
  FailsafeStop,          ///< commands were silent for the control timeout: the vehicle was stopped
  LinkFaultStarted,      ///< a fault on the link began, planned or triggered
  VehicleFaultStarted,   ///< a fault on the vehicle's drive began
  WeatherChanged,        ///< the fog or the time of day changed
  InstructorOrderGiven,  ///< the instructor paused, resumed, restarted or ended the run
  InstructorMessage,     ///< the instructor sent the trainee a message
  InstructorNote,        ///< the instructor noted something on the timeline
};
/// Number of EventKind values.
inline constexpr int kEventKindCount = int(EventKind::InstructorNote) + 1;

/// Who caused an event. The assessment scores the trainee's own; reports list the rest apart.
enum class EventSource : uint8_t {
  Trainee,         ///< the operator's controls, and what their driving did
  Instructor,      ///< the instructor's panel or station
  Failsafe,        ///< the radio link's failsafe, acting on silent commands
  StabilityGuard,  ///< the guard that resets a vehicle gone unstable
  Scenario,        ///< planned in the scenario file (its `[[faults]]`)
  System,          ///< the simulator itself: objectives settled, the run's end, the link's state
};
/// Number of EventSource values.
inline constexpr int kEventSourceCount = int(EventSource::System) + 1;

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

/// StabilityReset: the vehicle was put back.
struct StabilityResetData {
  double safe_time = 0.0;  ///< when the restored pose was taken (s)
};
/// BodyRemoved: an unstable body taken out of the world.
struct BodyRemovedData {
  BodyId body;                         ///< which
  BodyRole role = BodyRole::Obstacle;  ///< what it was
};
/// GearChanged.
struct GearChangedData {
  Gear gear = Gear::Normal;  ///< the new gear
};
/// HandbrakeChanged.
struct HandbrakeChangedData {
  bool engaged = false;  ///< set (true) or released
};
/// Impact: a hard contact of the vehicle.
struct ImpactData {
  VehiclePart part = VehiclePart::None;  ///< the vehicle's part it went through
  BodyRole hit = BodyRole::Terrain;      ///< the kind of body hit
  PropId prop;                           ///< the prop hit, if it was one
  ObstacleId obstacle;                   ///< the obstacle hit, if it was one
  PlantId plant;                         ///< the tree or rock hit, if it was one
  double impulse = 0.0;                  ///< normal impulse of the contact (N s)
};
/// Break: a prop broke.
struct BreakData {
  PropId prop;                           ///< which
  Material material = Material::Wood;    ///< what it was made of
  VehiclePart part = VehiclePart::None;  ///< the vehicle's part that broke it
  double energy = 0.0;                   ///< energy the impulses took out (J)
};
/// FragmentsExpired.
struct FragmentsExpiredData {
  PropId prop;  ///< whose fragments went
};
/// What Attach and Release say: the prop and how it is held.
struct PropHoldData {
  PropId prop;             ///< the prop
  Hold hold = Hold::None;  ///< rope or deck
};
/// Attach.
struct AttachData : PropHoldData {};
/// Release.
struct ReleaseData : PropHoldData {};
/// RopeTaut.
struct RopeTautData {
  PropId prop;  ///< the prop on the rope
};
/// ObjectiveDone.
struct ObjectiveDoneData {
  ObjectiveId objective;  ///< which
};
/// ObjectiveFailed.
struct ObjectiveFailedData {
  ObjectiveId objective;  ///< which
};
/// RunFinished.
struct RunFinishedData {
  RunState result = RunState::Running;  ///< how it ended
};
/// ActionRefused.
struct ActionRefusedData {
  Hold hold = Hold::None;           ///< what was asked: rope (tow) or deck (carry)
  Refusal refusal = Refusal::None;  ///< why it was refused
};
/// VehicleReset.
struct VehicleResetData {
  double safe_time = 0.0;  ///< when the restored pose was taken (s)
};
/// What LinkLost and LinkRestored say.
struct LinkMarginData {
  double margin_db = 0.0;  ///< the signal margin then (dB)
};
/// LinkLost.
struct LinkLostData : LinkMarginData {};
/// LinkRestored.
struct LinkRestoredData : LinkMarginData {};
/// FailsafeStop.
struct FailsafeStopData {};
/// LinkFaultStarted.
struct LinkFaultStartedData {
  LinkFault fault;  ///< the fault
};

/// VehicleFaultStarted.
struct VehicleFaultStartedData {
  VehicleFault fault;  ///< the fault
};
/// WeatherChanged.
struct WeatherChangedData {
  WeatherChange weather;  ///< the fog and time of day from now on
};
/// InstructorOrderGiven.
struct InstructorOrderData {
  InstructorOrder order = InstructorOrder::Pause;  ///< what was ordered
};
/// What InstructorMessage and InstructorNote say.
struct InstructorWordsData {
  std::string text;  ///< the words, UTF-8
};
/// InstructorMessage.
struct InstructorMessageData : InstructorWordsData {};
/// InstructorNote.
struct InstructorNoteData : InstructorWordsData {};

/// The payload of an event, one alternative per EventKind in its order.
using EventData =
    std::variant<StabilityResetData, BodyRemovedData, GearChangedData, HandbrakeChangedData,
                 ImpactData, BreakData, FragmentsExpiredData, AttachData, ReleaseData, RopeTautData,
                 ObjectiveDoneData, ObjectiveFailedData, RunFinishedData, ActionRefusedData,
                 VehicleResetData, LinkLostData, LinkRestoredData, FailsafeStopData,
                 LinkFaultStartedData, VehicleFaultStartedData, WeatherChangedData,
                 InstructorOrderData, InstructorMessageData, InstructorNoteData>;
static_assert(std::variant_size_v<EventData> == size_t(kEventKindCount));

/// One event, stamped with the simulation time it happened at and who caused it.
struct Event {
  /// An event carrying `data` (its kind follows from the type) at `time` and `position`.
  template <typename Data>
  Event(double time, const Vec3& position, EventSource source, Data data)
      : time(time), position(position), source(source), data(std::move(data)) {}

  /// What happened.
  EventKind kind() const { return EventKind(data.index()); }
  /// The payload when it is of type `Data`, else null.
  template <typename Data>
  const Data* get() const {
    return std::get_if<Data>(&data);
  }
  /// The prop the event is about (impact, break, fragments, attach, release, rope); invalid
  /// when none.
  PropId prop() const;

  double time = 0.0;                         ///< simulation time (s)
  Vec3 position = Vec3::Zero();              ///< where, when it has a place
  EventSource source = EventSource::System;  ///< who caused it
  EventData data;                            ///< what it says
};

/// A visitor of EventData made of one lambda per alternative (or a generic one for the rest).
template <typename... Lambdas>
struct Overloaded : Lambdas... {
  using Lambdas::operator()...;
};
/// clang before 17 deduces no aggregate's template arguments by itself.
template <typename... Lambdas>
Overloaded(Lambdas...) -> Overloaded<Lambdas...>;

/// How a kind of event reads to the trainee.
enum class EventTone : uint8_t {
  Neutral,  ///< information
  Bad,      ///< a mistake or a loss: warning colour on the HUD, a red mark in the review
};

/// Where a kind of event stands in a run's story.
enum class EventRole : uint8_t {
  Control,    ///< the echo of a control (gear, handbrake): no mark in the review
  Outcome,    ///< an objective settled or the run's end: the result, not its cause
  Happening,  ///< something that happened in the world or on the link
};

/// What the HUD, the log and the reports need to know of a kind of event: one row per kind.
struct EventKindInfo {
  const char* name;  ///< in logs and JSON ("impact")
  EventTone tone;    ///< how it reads
  EventRole role;    ///< its place in the story
};

/// The row of `kind` (an out-of-range value reads as "unknown").
const EventKindInfo& eventKindInfo(EventKind kind);
/// Short lower-case name of an event kind, for logs and JSON ("impact").
inline const char* eventKindName(EventKind kind) {
  return eventKindInfo(kind).name;
}
/// Name of an event source as logs and reports write it ("stability_guard").
const char* eventSourceName(EventSource source);
/// Name of a material as scenario files write it ("glass").
const char* materialName(Material material);
/// Name of a vehicle part ("spike").
const char* vehiclePartName(VehiclePart part);
/// Name of a body role ("obstacle").
const char* bodyRoleName(BodyRole role);
/// Name of a run state as reports write it ("success", "time-out").
const char* runStateName(RunState state);
/// Name of a hold as reports write it ("tow_rope", "deck", "none").
const char* holdName(Hold hold);

}  // namespace rcvsim
