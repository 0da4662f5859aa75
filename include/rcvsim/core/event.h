// Events the simulation emits; the HUD, audio and the headless run read them.
#pragma once

#include <string>

#include "rcvsim/core/math.h"

namespace rcvsim {

/// What happened.
enum class EventKind {
  StabilityReset,    ///< a body went non-finite or absurdly fast; the vehicle was reset
  BodyRemoved,       ///< a non-vehicle body went unstable and was taken out of the world
  GearChanged,       ///< the operator changed gear
  HandbrakeChanged,  ///< the handbrake was set or released
  Impact,            ///< the vehicle hit something hard
  Break,             ///< a prop broke into fragments (detail: material and name; value: J)
  FragmentsExpired,  ///< a broken prop's fragments reached their lifetime and were removed
  Attach,            ///< a tow rope was tied or a load picked up
  Release,           ///< a tow rope was untied or a load set down
  RopeTaut,          ///< the tow rope went taut
  ObjectiveDone,     ///< an objective was met (detail: which)
  ObjectiveFailed,   ///< an objective was failed (detail: which)
  RunFinished,       ///< the run ended (detail: success, failure or time-out)
};

/// One event, stamped with the simulation time it happened at.
struct Event {
  EventKind kind;                ///< what happened
  double time = 0.0;             ///< simulation time (s)
  Vec3 position = Vec3::Zero();  ///< where, when it has a place
  std::string detail;            ///< human-readable detail for logs and the HUD
  double value = 0.0;            ///< a magnitude where the kind has one (break: energy, J)
};

/// Short lower-case name of an event kind, for logs and JSON.
const char* eventKindName(EventKind kind);

}  // namespace rcvsim
